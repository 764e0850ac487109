// SPDX-License-Identifier: GPL-3.0-or-later
// The workbench's main window: tabs (EENM-PID first), menus, shortcuts, status bar, settings, language.
#include "widgets/main_window.h"

#include "widgets/device/dsp_panel.h"

#include "widgets/eenm/eenm_tab.h"
#include "widgets/plot/response_plot.h"
#include "widgets/report/chair_report.h"
#include "widgets/report/report_details_dialog.h"
#include "widgets/session_recovery.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/wheelchair_tab.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>

namespace rehab::widgets {

namespace {
constexpr const char *RecentKey = "recentPatientFiles";
constexpr const char *GeometryKey = "mainWindow/geometry";
constexpr const char *StateKey = "mainWindow/state";
constexpr const char *LanguageKey = "language";
constexpr int StatusTimeoutMs = 5000;
constexpr const char *RecentChairKey = "recentChairFiles";

QString patientFilter()
{
    return QCoreApplication::translate("rehab::widgets::MainWindow", "Patient files (*.json);;All files (*)");
}

QString chairFilter()
{
    return QCoreApplication::translate("rehab::widgets::MainWindow", "Chair files (*.chair.json *.json);;All files (*)");
}
} // namespace

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
{
    setObjectName(QStringLiteral("mainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/rehab/icons/rehab-workbench.svg")));
    m_recovery = new SessionRecovery(this);
    m_recovery->setSource([this] { return sessionSnapshot(); });
    connect(m_recovery, &SessionRecovery::failed, this, [this](const QString &m) { statusBar()->showMessage(m, StatusTimeoutMs * 2); });
    buildUi();
    QSettings settings;
    restoreGeometry(settings.value(QLatin1String(GeometryKey)).toByteArray());
    restoreState(settings.value(QLatin1String(StateKey)).toByteArray());
    if (!settings.contains(QLatin1String(GeometryKey))) {
        const QRect avail = screen()->availableGeometry();
        resize(qMin(1440, avail.width()), qMin(880, avail.height()));
    }
}

MainWindow::~MainWindow() = default;

void MainWindow::buildUi()
{
    m_tabs = new QTabWidget(this);
    m_tabs->setObjectName(QStringLiteral("mainTabs"));
    m_tabs->setDocumentMode(true);
    m_eenm = new EenmTab(m_tabs);
    m_tabs->addTab(m_eenm, tr("EENM-PID"));
    m_tabs->setTabToolTip(0, tr("Design the digital PID of the neuromuscular electrical stimulator."));
    m_wheelchair = new WheelchairTab(m_tabs);
    m_tabs->addTab(m_wheelchair, tr("Wheelchair"));
    m_tabs->setTabToolTip(1, tr("Tune the speed loops, the sip-and-puff decoder and the DSP of the wheelchair."));
    setCentralWidget(m_tabs);

    delete m_designStatus;
    m_designStatus = new QLabel(this);
    m_designStatus->setObjectName(QStringLiteral("designStatusLabel"));
    // a fixed width: a changing text must not relayout the whole window on every design
    m_designStatus->setFixedWidth(m_designStatus->fontMetrics().horizontalAdvance(QString(44, QLatin1Char('m'))) / 2);
    m_designStatus->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    statusBar()->addPermanentWidget(m_designStatus);
    connect(m_eenm, &EenmTab::designed, this, [this](double ms) {
        const auto &r = m_eenm->result();
        m_designStatus->setText(r.ok() ? tr("Designed and simulated in %1 ms").arg(ms, 0, 'f', 1)
                                       : tr("Cannot design: see the results"));
    });
    connect(m_wheelchair, &WheelchairTab::statusMessage, this, [this](const QString &m) { statusBar()->showMessage(m, StatusTimeoutMs); });
    connect(m_eenm, &EenmTab::statusMessage, this, [this](const QString &m) { statusBar()->showMessage(m, StatusTimeoutMs); });
    connect(m_eenm, &EenmTab::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_eenm, &EenmTab::patientPathChanged, this, &MainWindow::updateTitle);
    connect(m_tabs, &QTabWidget::currentChanged, this, &MainWindow::updateTitle);
    connect(m_wheelchair->document(), &ChairDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_wheelchair->document(), &ChairDocument::pathChanged, this, &MainWindow::updateTitle);
    // Every change of the study (each one is designed) or of the chair reaches the recovery file a little later.
    connect(m_eenm, &EenmTab::designed, m_recovery, &SessionRecovery::markChanged);
    connect(m_eenm, &EenmTab::modifiedChanged, m_recovery, &SessionRecovery::markChanged);
    connect(m_eenm, &EenmTab::patientPathChanged, m_recovery, &SessionRecovery::markChanged);
    ChairDocument *chair = m_wheelchair->document();
    connect(chair, &ChairDocument::setupChanged, m_recovery, &SessionRecovery::markChanged);
    connect(chair, &ChairDocument::loopChanged, m_recovery, &SessionRecovery::markChanged);
    connect(chair, &ChairDocument::modifiedChanged, m_recovery, &SessionRecovery::markChanged);
    connect(chair, &ChairDocument::pathChanged, m_recovery, &SessionRecovery::markChanged);
    m_eenm->designNow();
    buildMenus();
    updateTitle();
}

void MainWindow::buildMenus()
{
    // The menus of the previous language leave the window at once but are deleted later: the language switch runs
    // inside the click on the Language menu's action, and that QMenu is still in its mouse event (deleting it there
    // writes to freed memory).
    for (QAction *a : menuBar()->actions())
        if (QMenu *m = a->menu()) {
            m->setParent(nullptr);
            m->deleteLater();
        }
    menuBar()->clear();
    QMenu *file = menuBar()->addMenu(tr("&File"));
    auto add = [this](QMenu *menu, const QString &text, QKeySequence key, const QString &tip, auto slot,
                      const char *name) {
        QAction *a = menu->addAction(text);
        a->setObjectName(QLatin1String(name));
        if (!key.isEmpty())
            a->setShortcut(key);
        a->setStatusTip(tip);
        a->setToolTip(tip);
        connect(a, &QAction::triggered, this, slot);
        return a;
    };
    add(file, tr("&New patient"), QKeySequence::New, tr("Start a new patient with the average muscle parameters."),
        [this] {
            if (maybeSave())
                m_eenm->newPatient();
        },
        "actionNew");
    add(file, tr("&Open patient…"), QKeySequence::Open, tr("Open a patient file."), [this] { open(); }, "actionOpen");
    m_recentMenu = file->addMenu(tr("Open &recent"));
    m_recentMenu->setObjectName(QStringLiteral("recentMenu"));
    rebuildRecentMenu();
    add(file, tr("&Save patient"), QKeySequence::Save, tr("Save the patient to its file."), [this] { save(); },
        "actionSave");
    add(file, tr("Save patient &as…"), QKeySequence::SaveAs, tr("Save the patient to a new file."),
        [this] { saveAs(); }, "actionSaveAs");
    file->addSeparator();
    add(file, tr("New &chair"), QKeySequence(), tr("Start a new chair with the paper's motors and the default limits."),
        [this] { newChair(); }, "actionNewChair");
    add(file, tr("Open c&hair…"), QKeySequence(), tr("Open a chair configuration file."), [this] { openChair(); },
        "actionOpenChair");
    m_recentChairMenu = file->addMenu(tr("Open recent c&hair"));
    m_recentChairMenu->setObjectName(QStringLiteral("recentChairMenu"));
    rebuildRecentChairMenu();
    add(file, tr("Save cha&ir"), QKeySequence(), tr("Save the chair to its file."), [this] { saveChair(); },
        "actionSaveChair");
    add(file, tr("Save chair as…"), QKeySequence(), tr("Save the chair to a new file."), [this] { saveChairAs(); },
        "actionSaveChairAs");
    file->addSeparator();
    add(file, tr("&Import measured response (CSV)…"), QKeySequence(tr("Ctrl+I")),
        tr("Overlay a measured force recording (columns t and y) on the plot."), [this] { importMeasured(); },
        "actionImport");
    add(file, tr("I&dentify from recording…"), QKeySequence(),
        tr("Fit the patient's β, ξ and ωn to a recorded stimulation step (CSV: time, stimulus, force)."),
        [this] { m_eenm->identifyInteractive(); }, "actionIdentify");
    add(file, tr("Export &data (CSV)…"), QKeySequence(tr("Ctrl+E")),
        tr("Save the simulated t, r, y, u, u applied and e as CSV."), [this] { exportCsv(); }, "actionExportCsv");
    add(file, tr("Export &plot…"), QKeySequence(tr("Ctrl+Shift+E")), tr("Save the force plot as PNG, SVG or PDF."),
        [this] { exportPlot(); }, "actionExportPlot");
    add(file, tr("Export &report (PDF)…"), QKeySequence::Print,
        tr("Write the PDF report for the patient's record."), [this] { exportReport(); }, "actionExportReport");
    add(file, tr("Export &chair report (PDF)…"), QKeySequence(),
        tr("Write the PDF report of the wheelchair tab's chair: motors, speed loops, decoder and DSP parameter set."),
        [this] { exportChairReport(); }, "actionExportChairReport");
    file->addSeparator();
    add(file, tr("&Quit"), QKeySequence::Quit, tr("Close the workbench."), [this] { close(); }, "actionQuit");

    QMenu *design = menuBar()->addMenu(tr("&Design"));
    add(design, tr("&Design && simulate"), QKeySequence(Qt::Key_F5), tr("Compute the gains and simulate now."),
        [this] { m_eenm->designNow(); }, "actionDesign");
    add(design, tr("&Copy gains"), QKeySequence(tr("Ctrl+Shift+C")),
        tr("Copy Kp, Ki, Kd, Ti, Td and Ts in the firmware's format."), [this] { m_eenm->copyGains(); },
        "actionCopyGains");

    QMenu *view = menuBar()->addMenu(tr("&View"));
    add(view, tr("&Reset zoom"), QKeySequence(tr("Ctrl+0")), tr("Show all the data on the plots."),
        [this] { m_eenm->resetZoom(); }, "actionResetZoom");
    add(view, tr("&Add to comparison"), QKeySequence(tr("Ctrl+K")),
        tr("Keep the current response on the plots for comparison."), [this] { m_eenm->addComparison(); },
        "actionCompare");
    add(view, tr("C&lear comparison"), QKeySequence(tr("Ctrl+Shift+K")),
        tr("Remove the kept and measured responses from the plots."), [this] { m_eenm->clearComparisons(); },
        "actionClearCompare");

    QMenu *language = menuBar()->addMenu(tr("&Language"));
    language->setObjectName(QStringLiteral("languageMenu"));
    auto *group = new QActionGroup(language);
    const std::pair<const char *, QString> langs[] = {{"en", QStringLiteral("English")},
                                                      {"pt_BR", QStringLiteral("Português (Brasil)")}};
    for (const auto &[code, label] : langs) {
        QAction *a = language->addAction(label);
        a->setObjectName(QStringLiteral("actionLanguage_%1").arg(QLatin1String(code)));
        a->setCheckable(true);
        a->setChecked(currentLanguage() == QLatin1String(code));
        group->addAction(a);
        const QString c = QLatin1String(code);
        connect(a, &QAction::triggered, this, [this, c] { switchLanguage(c); });
    }

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    add(help, tr("&About Rehab Control Workbench"), QKeySequence(), tr("Version and licence."), [this] { about(); },
        "actionAbout");
}

QStringList MainWindow::recentFiles() const
{
    return QSettings().value(QLatin1String(RecentKey)).toStringList();
}

void MainWindow::rebuildRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files = recentFiles();
    for (const QString &f : files) {
        QAction *a = m_recentMenu->addAction(QFileInfo(f).fileName());
        a->setToolTip(f);
        a->setStatusTip(f);
        connect(a, &QAction::triggered, this, [this, f] {
            if (maybeSave())
                openPatientFile(f);
        });
    }
    m_recentMenu->setEnabled(!files.isEmpty());
}

void MainWindow::addRecentFile(const QString &path)
{
    QStringList files = recentFiles();
    const QString abs = QFileInfo(path).absoluteFilePath();
    files.removeAll(abs);
    files.prepend(abs);
    while (files.size() > MaxRecentFiles)
        files.removeLast();
    QSettings().setValue(QLatin1String(RecentKey), files);
    rebuildRecentMenu();
}

void MainWindow::updateTitle()
{
    const QString path = m_eenm->patientPath();
    const QString name = path.isEmpty() ? tr("Untitled patient") : QFileInfo(path).fileName();
    setWindowTitle(tr("%1[*] — Rehab Control Workbench").arg(name));
    setWindowModified(m_eenm->isModified());
    if (m_tabs->currentWidget() == m_wheelchair) {
        const QString chairPath = m_wheelchair->document()->path();
        const QString chairName = chairPath.isEmpty() ? tr("Untitled chair") : QFileInfo(chairPath).fileName();
        setWindowTitle(tr("%1[*] — Rehab Control Workbench").arg(chairName));
        setWindowModified(m_wheelchair->document()->isModified());
    }
}

void MainWindow::showError(const QString &title, const QString &message)
{
    statusBar()->showMessage(message, StatusTimeoutMs * 2);
    QMessageBox box(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
    box.setObjectName(QStringLiteral("errorBox"));
    box.exec();
}

bool MainWindow::openPatientFile(const QString &path)
{
    if (auto e = m_eenm->openPatient(path)) {
        showError(tr("Cannot open the patient file"), *e);
        return false;
    }
    addRecentFile(path);
    if (m_eenm->openedFileVersion() < 2)
        statusBar()->showMessage(tr("Opened %1: an older patient file with the patient only; the specifications and "
                                    "the simulation are the defaults. Check them, then save to keep them with the patient.")
                                     .arg(QDir::toNativeSeparators(path)),
                                 StatusTimeoutMs * 3);
    else
        statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), StatusTimeoutMs);
    return true;
}

bool MainWindow::savePatientTo(const QString &path)
{
    if (auto e = m_eenm->savePatient(path)) {
        showError(tr("Cannot save the patient file"), *e);
        return false;
    }
    addRecentFile(path);
    statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), StatusTimeoutMs);
    return true;
}

bool MainWindow::save()
{
    if (m_eenm->patientPath().isEmpty())
        return saveAs();
    return savePatientTo(m_eenm->patientPath());
}

bool MainWindow::saveAs()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save patient"), m_eenm->patientPath(), patientFilter());
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".json");
    return savePatientTo(path);
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open patient"), QString(), patientFilter());
    if (!path.isEmpty())
        openPatientFile(path);
}

bool MainWindow::maybeSave()
{
    if (!maybeSaveChair())
        return false;
    if (!m_eenm->isModified())
        return true;
    QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                    tr("The patient has changes that are not saved. Save them before going on?"),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("unsavedChangesBox"));
    box.setDefaultButton(QMessageBox::Save);
    const int answer = box.exec();
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

QStringList MainWindow::recentChairFiles() const
{
    return QSettings().value(QLatin1String(RecentChairKey)).toStringList();
}

void MainWindow::rebuildRecentChairMenu()
{
    m_recentChairMenu->clear();
    const QStringList files = recentChairFiles();
    for (const QString &f : files) {
        QAction *a = m_recentChairMenu->addAction(QFileInfo(f).fileName());
        a->setToolTip(f);
        a->setStatusTip(f);
        connect(a, &QAction::triggered, this, [this, f] {
            if (maybeSaveChair())
                openChairFile(f);
        });
    }
    m_recentChairMenu->setEnabled(!files.isEmpty());
}

void MainWindow::addRecentChairFile(const QString &path)
{
    QStringList files = recentChairFiles();
    const QString abs = QFileInfo(path).absoluteFilePath();
    files.removeAll(abs);
    files.prepend(abs);
    while (files.size() > MaxRecentFiles)
        files.removeLast();
    QSettings().setValue(QLatin1String(RecentChairKey), files);
    rebuildRecentChairMenu();
}

bool MainWindow::openChairFile(const QString &path)
{
    if (auto e = m_wheelchair->document()->open(path)) {
        showError(tr("Cannot open the chair file"), *e);
        return false;
    }
    addRecentChairFile(path);
    m_tabs->setCurrentWidget(m_wheelchair);
    statusBar()->showMessage(tr("Opened the chair %1").arg(QDir::toNativeSeparators(path)), StatusTimeoutMs);
    return true;
}

bool MainWindow::saveChairTo(const QString &path)
{
    if (auto e = m_wheelchair->document()->save(path)) {
        showError(tr("Cannot save the chair file"), *e);
        return false;
    }
    addRecentChairFile(path);
    statusBar()->showMessage(tr("Saved the chair %1").arg(QDir::toNativeSeparators(path)), StatusTimeoutMs);
    return true;
}

void MainWindow::newChair()
{
    if (!maybeSaveChair())
        return;
    m_wheelchair->document()->newChair();
    m_tabs->setCurrentWidget(m_wheelchair);
}

void MainWindow::openChair()
{
    if (!maybeSaveChair())
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open chair"), QString(), chairFilter());
    if (!path.isEmpty())
        openChairFile(path);
}

bool MainWindow::saveChair()
{
    if (m_wheelchair->document()->path().isEmpty())
        return saveChairAs();
    return saveChairTo(m_wheelchair->document()->path());
}

bool MainWindow::saveChairAs()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save chair"), m_wheelchair->document()->path(), chairFilter());
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".chair.json");
    return saveChairTo(path);
}

bool MainWindow::maybeSaveChair()
{
    if (!m_wheelchair->document()->isModified())
        return true;
    QMessageBox box(QMessageBox::Warning, tr("Unsaved chair"),
                    tr("The chair has changes that are not saved. Save them before going on?"),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("unsavedChairBox"));
    box.setDefaultButton(QMessageBox::Save);
    const int answer = box.exec();
    if (answer == QMessageBox::Save)
        return saveChair();
    return answer == QMessageBox::Discard;
}

std::optional<ClinicianFields> MainWindow::askReportDetails()
{
    ReportDetailsDialog dialog(clinicianFieldsFromSettings(), this);
    if (dialog.exec() != QDialog::Accepted)
        return std::nullopt;
    const ClinicianFields fields = dialog.fields();
    saveClinicianFields(fields);
    return fields;
}

void MainWindow::exportReport()
{
    const auto clinician = askReportDetails();
    if (!clinician)
        return;
    QString path = QFileDialog::getSaveFileName(this, tr("Export report"), QString(), tr("PDF files (*.pdf)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".pdf");
    if (auto e = m_eenm->exportReport(path, *clinician))
        showError(tr("Cannot export the report"), *e);
    else
        statusBar()->showMessage(tr("Report written to %1").arg(QDir::toNativeSeparators(path)), StatusTimeoutMs);
}

void MainWindow::exportChairReport()
{
    const auto clinician = askReportDetails();
    if (!clinician)
        return;
    QString path = QFileDialog::getSaveFileName(this, tr("Export chair report"), QString(), tr("PDF files (*.pdf)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".pdf");
    ChairReportOptions options;
    options.chairFilePath = m_wheelchair->document()->path();
    options.clinician = *clinician;
    if (auto e = writeChairReport(path, m_wheelchair->document()->setup(), options))
        showError(tr("Cannot export the chair report"), *e);
    else
        statusBar()->showMessage(tr("Chair report written to %1").arg(QDir::toNativeSeparators(path)), StatusTimeoutMs);
}

void MainWindow::exportPlot()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export plot"), QString(),
                                                      tr("PNG image (*.png);;SVG drawing (*.svg);;PDF (*.pdf)"));
    if (path.isEmpty())
        return;
    if (auto e = m_eenm->forcePlot()->exportTo(path))
        showError(tr("Cannot export the plot"), *e);
    else
        statusBar()->showMessage(tr("Plot written to %1").arg(QDir::toNativeSeparators(path)), StatusTimeoutMs);
}

void MainWindow::exportCsv()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export data"), QString(), tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    if (auto e = m_eenm->exportTraceCsv(path))
        showError(tr("Cannot export the data"), *e);
    else
        statusBar()->showMessage(tr("Data written to %1").arg(QDir::toNativeSeparators(path)), StatusTimeoutMs);
}

void MainWindow::importMeasured()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Import measured response"), QString(),
                                                      tr("CSV files (*.csv *.txt);;All files (*)"));
    if (path.isEmpty())
        return;
    if (auto e = m_eenm->importMeasured(path))
        showError(tr("Cannot import the measurement"), *e);
}

void MainWindow::about()
{
    QMessageBox::about(this, tr("About Rehab Control Workbench"),
                       tr("<b>Rehab Control Workbench %1</b><p>Design, simulation and configuration of the digital "
                          "PID of a neuromuscular electrical stimulator (EENM).</p><p>GPL-3.0-or-later. Plots by "
                          "QCustomPlot.</p>")
                           .arg(QStringLiteral(REHAB_VERSION)));
}

void MainWindow::switchLanguage(const QString &code)
{
    if (code == currentLanguage())
        return;
    installTranslations(code);
    setLocale(QLocale()); // the spin boxes of the rebuilt widgets inherit the window's locale, not the default
    QSettings().setValue(QLatin1String(LanguageKey), code);
    // Rebuild the widgets in the new language, keeping the study, the file and the modified flag.
    const auto spec = m_eenm->studySpec();
    const QString path = m_eenm->patientPath();
    const bool modified = m_eenm->isModified();
    const wheelchair::ChairSetup chair = m_wheelchair->document()->setup();
    const QString chairPath = m_wheelchair->document()->path();
    const bool chairModified = m_wheelchair->document()->isModified();
    const int currentTab = m_tabs->currentIndex();
    // The chair's link (and its virtual chair, and the telemetry) is handed over, not closed: the language is no reason
    // to drop a connection.
    auto *oldDevice = m_wheelchair->findChild<DspPanel *>(QStringLiteral("dspPanel"));
    DspPanel::ConnectionHandle link = oldDevice ? oldDevice->takeConnection() : DspPanel::ConnectionHandle{};
    QWidget *old = m_tabs;
    buildUi();
    delete old;
    if (auto *device = m_wheelchair->findChild<DspPanel *>(QStringLiteral("dspPanel")); device && link)
        device->adoptConnection(std::move(link));
    m_wheelchair->document()->setSetup(chair);
    m_wheelchair->document()->setPath(chairPath);
    m_wheelchair->document()->setModified(chairModified);
    m_tabs->setCurrentIndex(currentTab);
    m_eenm->setStudySpec(spec);
    m_eenm->adoptPath(path);
    m_eenm->setModified(modified);
    updateTitle();
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue(QLatin1String(GeometryKey), saveGeometry());
    settings.setValue(QLatin1String(StateKey), saveState());
    m_recovery->finish(); // a clean exit: nothing to recover
    event->accept();
}

SessionSnapshot MainWindow::sessionSnapshot() const
{
    SessionSnapshot s;
    s.study = m_eenm->studySpec();
    s.patientPath = m_eenm->patientPath();
    s.patientModified = m_eenm->isModified();
    s.chair = m_wheelchair->document()->setup();
    s.chairPath = m_wheelchair->document()->path();
    s.chairModified = m_wheelchair->document()->isModified();
    return s;
}

void MainWindow::restoreSession(const SessionSnapshot &s)
{
    m_eenm->setStudySpec(s.study);
    m_eenm->adoptPath(s.patientPath);
    m_eenm->setModified(s.patientModified);
    ChairDocument *chair = m_wheelchair->document();
    chair->setSetup(s.chair);
    chair->setPath(s.chairPath);
    chair->setModified(s.chairModified);
    updateTitle();
}

void MainWindow::saveSessionBeforeExit()
{
    m_exiting = true;
    if (auto e = m_recovery->saveNow())
        qCWarning(lcSession) << *e;
    else if (m_recovery->isStarted())
        qCInfo(lcSession) << "session kept in" << m_recovery->path() << "before exiting";
}

bool MainWindow::startSessionRecovery()
{
    QString error;
    const std::optional<SessionSnapshot> pending = m_recovery->pending(&error);
    bool restored = false;
    if (pending) {
        const QString when = QLocale().toString(pending->savedAt.toLocalTime(), QLocale::ShortFormat);
        const auto name = [](const QString &path, const QString &untitled) {
            return path.isEmpty() ? untitled : QDir::toNativeSeparators(path);
        };
        QString what;
        if (pending->patientModified)
            what += QStringLiteral("<li>%1</li>").arg(tr("the patient %1 (%2), changed and not saved")
                                                          .arg(name(pending->patientPath, tr("Untitled patient")),
                                                               pending->study.patient.name)
                                                          .toHtmlEscaped());
        if (pending->chairModified)
            what += QStringLiteral("<li>%1</li>").arg(tr("the chair %1, changed and not saved")
                                                          .arg(name(pending->chairPath, tr("Untitled chair")))
                                                          .toHtmlEscaped());
        QMessageBox box(QMessageBox::Question, tr("Restore the unsaved work?"),
                        tr("<p>Rehab Control Workbench did not close properly. A copy of the work that was not saved "
                           "was kept at %1:</p><ul>%2</ul><p>Restore it? It is not written to its files until you save "
                           "it.</p>")
                            .arg(when.toHtmlEscaped(), what),
                        QMessageBox::Yes | QMessageBox::Discard, this);
        box.setObjectName(QStringLiteral("sessionRecoveryBox"));
        box.setTextFormat(Qt::RichText);
        box.button(QMessageBox::Yes)->setText(tr("&Restore"));
        box.setDefaultButton(QMessageBox::Yes);
        qCInfo(lcSession) << "offering to restore" << m_recovery->path();
        box.exec();
        if (m_exiting) // terminated while asking: the file stays for the next start
            return false;
        if (box.clickedButton() == box.button(QMessageBox::Yes)) {
            restoreSession(*pending);
            restored = true;
            statusBar()->showMessage(tr("The unsaved work was restored: save the patient and the chair to keep it."),
                                     StatusTimeoutMs * 2);
        } else {
            m_recovery->setPendingAside();
        }
    } else if (!error.isEmpty()) {
        showError(tr("Cannot restore the unsaved work"), error);
        m_recovery->setPendingAside();
    }
    m_recovery->start();
    if (restored)
        m_recovery->saveNow(); // the restored work is at once in the file again (and still only there)
    return restored;
}

} // namespace rehab::widgets
