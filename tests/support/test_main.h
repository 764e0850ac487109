// SPDX-License-Identifier: GPL-3.0-or-later
// The first header of every test file (each runner's precompiled header): QTEST_MAIN and its kin register the file's
// test with the runner instead of defining main, under the file's name (tst_foo.cpp -> tst_foo).
#pragma once

#include "tests/support/test_runner.h"

#include <QtTest>

// Qt's QTEST_MAIN, QTEST_GUILESS_MAIN and QTEST_APPLESS_MAIN all expand QTEST_MAIN_WRAPPER (qtest.h, Qt 6): the same
// body, in a function of the file's own. The name comes from __FILE__, not from a macro defined per file, so that
// one precompiled header serves every file of a runner (GCC refuses a PCH when a macro it uses is defined
// differently).
#undef QTEST_MAIN_WRAPPER
#define QTEST_MAIN_WRAPPER(TestObject, ...) REHAB_TEST_MAIN(TestObject, __COUNTER__ __VA_OPT__(, ) __VA_ARGS__)
// The names carry __COUNTER__ (expanded first, through REHAB_TEST_MAIN): the files of a runner may be compiled as one
// translation unit (the unity build), and each needs its own.
#define REHAB_TEST_MAIN(TestObject, id, ...) REHAB_TEST_MAIN_(TestObject, id __VA_OPT__(, ) __VA_ARGS__)
#define REHAB_TEST_MAIN_(TestObject, id, ...)                                                                        \
    namespace {                                                                                                      \
    int rehabTestMain##id(int argc, char *argv[])                                                                    \
    {                                                                                                                \
        TESTLIB_SELFCOVERAGE_START(#TestObject)                                                                      \
        QT_PREPEND_NAMESPACE(QTest::Internal::callInitMain)<TestObject>();                                           \
        __VA_ARGS__                                                                                                  \
        TestObject tc;                                                                                               \
        QTEST_SET_MAIN_SOURCE_PATH                                                                                   \
        return QTest::qExec(&tc, argc, argv);                                                                        \
    }                                                                                                                \
    [[maybe_unused]] const bool rehabTestRegistered##id = rehab::test::registerTestMain(__FILE__, &rehabTestMain##id); \
    }
