// SPDX-License-Identifier: GPL-3.0-or-later
// Force-included into every test file: its QTEST_MAIN, renamed by -Dmain=rehab_test_main_<name>, joins the runner.
#pragma once

#include "tests/support/test_runner.h"

int main(int argc, char *argv[]); // the test file's own QTEST_MAIN, under its per-file name

namespace {
[[maybe_unused]] const bool rehabTestRegistered = rehab::test::registerTestMain(REHAB_TEST_NAME, &main);
} // namespace
