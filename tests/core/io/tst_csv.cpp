// SPDX-License-Identifier: GPL-3.0-or-later
// CSV: parsing recordings (headers, separators, comments, errors) and writing traces.
#include "core/io/csv.h"

#include <QtTest>

using namespace rehab::io;

class TestCsv : public QObject {
    Q_OBJECT
private slots:
    void headerAndRows();
    void separators();
    void errors_data();
    void errors();
    void writeAndReadBack();
};

void TestCsv::headerAndRows()
{
    const CsvReadResult r = parseCsv(QStringLiteral("# recorded 2026-12-13\nt,stimulus,force\n0,0,0\n0.001,1,0.5\r\n0.002,1,0.75\n"), 3);
    QVERIFY2(r.table, qPrintable(r.error));
    QCOMPARE(r.table->header, (QStringList{QStringLiteral("t"), QStringLiteral("stimulus"), QStringLiteral("force")}));
    QCOMPARE(r.table->rowCount(), std::size_t{3});
    QCOMPARE(r.table->columns[2][2], 0.75);
}

void TestCsv::separators()
{
    QCOMPARE(parseCsv(QStringLiteral("1;2\n3;4\n")).table->columns[1][1], 4.0);
    QCOMPARE(parseCsv(QStringLiteral("1\t2\n3\t4\n")).table->columns[0][1], 3.0);
    QVERIFY(parseCsv(QStringLiteral("1e-3,2.5E+2\n")).table);
}

void TestCsv::errors_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("mentions");
    QTest::addColumn<int>("minColumns");
    QTest::newRow("empty") << "" << "no data" << 1;
    QTest::newRow("text in data") << "t,y\n0,1\n0.1,abc\n" << "Line 3" << 1;
    QTest::newRow("ragged") << "0,1\n0.1\n" << "Line 2" << 1;
    QTest::newRow("too few columns") << "0,1\n" << "at least 3" << 3;
    QTest::newRow("nan") << "0,nan,1\n" << "Line 1" << 1;
}

void TestCsv::errors()
{
    QFETCH(QString, text);
    QFETCH(QString, mentions);
    QFETCH(int, minColumns);
    const CsvReadResult r = parseCsv(text, minColumns);
    QVERIFY(!r.table);
    QVERIFY2(r.error.contains(mentions), qPrintable(r.error));
}

void TestCsv::writeAndReadBack()
{
    QTemporaryDir dir;
    const std::vector<double> t{0.0, 0.001, 0.002}, y{0.1, 1.0 / 3.0, 2.0};
    const QString path = dir.filePath(QStringLiteral("out.csv"));
    QVERIFY(!writeCsvFile(path, {QStringLiteral("t"), QStringLiteral("y")}, {&t, &y}));
    const CsvReadResult r = readCsvFile(path, 2);
    QVERIFY(r.table);
    QCOMPARE(r.table->columns[1][1], 1.0 / 3.0); // full precision
    QCOMPARE(r.table->header.first(), QStringLiteral("t"));
}

QTEST_GUILESS_MAIN(TestCsv)
#include "tst_csv.moc"
