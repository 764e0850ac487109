// SPDX-License-Identifier: GPL-3.0-or-later
// The plot wrapper: data kept as given, view fitting, markers, and PNG/SVG/PDF/CSV export.
#include "core/io/csv.h"
#include "widgets/plot/response_plot.h"

#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

using rehab::widgets::PlotMarker;
using rehab::widgets::ResponsePlot;

class TestResponsePlot : public QObject {
    Q_OBJECT

    static void fill(ResponsePlot &p)
    {
        std::vector<double> t(20001), y(20001);
        for (std::size_t i = 0; i < t.size(); ++i) {
            t[i] = double(i) * 1e-3;
            y[i] = 1.0 - std::exp(-t[i]);
        }
        y[12345] = 3.0; // a one-sample spike must survive the decimation for drawing
        p.addLevel(QStringLiteral("Setpoint"), 1.0, 0.0, 20.0, Qt::gray);
        p.addBand(QStringLiteral("Band"), 0.98, 1.02, 0.0, 20.0, Qt::green);
        p.addSeries(QStringLiteral("y"), t, y, Qt::blue);
        p.setMarkers({{QStringLiteral("peak"), 12.345, 3.0}});
        p.finish();
    }

private slots:
    void keepsDataAndFitsView()
    {
        ResponsePlot p;
        fill(p);
        QCOMPARE(p.series().size(), std::size_t(4));
        QCOMPARE(p.series()[3].y.size(), std::size_t(20001));
        // the data's 0..20 s with 1.5 % on each side, so that the t = 0 spike is not drawn under the y axis
        QCOMPARE(p.xMin(), -0.3);
        QCOMPARE(p.xMax(), 20.3);
        QVERIFY(p.yMax() > 3.0); // the spike is in view
        QCOMPARE(p.markers().size(), std::size_t(1));
        p.clear();
        QVERIFY(p.series().empty());
    }

    void exports_data()
    {
        QTest::addColumn<QString>("suffix");
        QTest::addColumn<QByteArray>("magic");
        QTest::newRow("png") << QStringLiteral("png") << QByteArray("\x89PNG");
        QTest::newRow("svg") << QStringLiteral("svg") << QByteArray("<?xml");
        QTest::newRow("pdf") << QStringLiteral("pdf") << QByteArray("%PDF");
    }

    void exports()
    {
        QFETCH(QString, suffix);
        QFETCH(QByteArray, magic);
        QTemporaryDir dir;
        ResponsePlot p;
        p.resize(800, 400);
        fill(p);
        const QString path = dir.filePath(QStringLiteral("plot.") + suffix);
        QCOMPARE(p.exportTo(path), std::nullopt);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray head = f.read(64);
        QVERIFY2(head.startsWith(magic), head.constData());
        if (suffix == QLatin1String("png")) {
            const QImage img(path);
            QCOMPARE(img.width(), 1800); // 900 px at 2x for high-DPI use
        }
        if (suffix == QLatin1String("svg")) {
            f.seek(0);
            QVERIFY(f.readAll().contains("<path")); // vector, not an embedded bitmap only
        }
    }

    void unknownImageTypeIsExplained()
    {
        ResponsePlot p;
        fill(p);
        const auto e = p.exportTo(QStringLiteral("/tmp/plot.bmpx"));
        QVERIFY(e.has_value());
        QVERIFY(e->contains(QStringLiteral(".png")));
    }

    void csvExport()
    {
        QTemporaryDir dir;
        ResponsePlot p;
        std::vector<double> x{0, 1, 2}, y{0, 0.5, 0.9};
        p.addSeries(QStringLiteral("y"), x, y, Qt::blue);
        p.addSeries(QStringLiteral("u"), x, {1, 2, 3}, Qt::red);
        const QString path = dir.filePath(QStringLiteral("plot.csv"));
        QCOMPARE(p.exportCsv(path), std::nullopt);
        const auto csv = rehab::io::readCsvFile(path, 4);
        QVERIFY(csv.table.has_value());
        QCOMPARE(csv.table->header, (QStringList{"y x", "y y", "u x", "u y"}));
        QCOMPARE(csv.table->columns[1], y);
        QCOMPARE(csv.table->columns[3].back(), 3.0);
    }
};

QTEST_MAIN(TestResponsePlot)
#include "tst_response_plot.moc"
