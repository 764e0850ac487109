// SPDX-License-Identifier: GPL-3.0-or-later
// The workbench's main window: tabs (EENM-PID first), menus, shortcuts, status bar, settings, language.
#pragma once

#include "widgets/report/report_layout.h"

#include <QMainWindow>
#include <QStringList>

#include <optional>

class QAction;
class QLabel;
class QMenu;
class QTabWidget;

namespace rehab::widgets {

class EenmTab;
class SessionRecovery;
struct SessionSnapshot;
class WheelchairTab;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    static constexpr int MaxRecentFiles = 8;

    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    EenmTab *eenmTab() const { return m_eenm; }
    WheelchairTab *wheelchairTab() const { return m_wheelchair; }
    QTabWidget *tabs() const { return m_tabs; }
    QStringList recentFiles() const;

    /// Opens a patient file, reporting errors in a message box (when interactive) and the status bar.
    bool openPatientFile(const QString &path);
    bool savePatientTo(const QString &path);
    /// Asks what to do with unsaved changes; true when it is fine to go on (saved or discarded).
    bool maybeSave();
    /// Switches the UI language, keeping the study; "en" or "pt_BR".
    void switchLanguage(const QString &code);
    /// The chair of the Wheelchair tab, like the patient: errors in a message box and the status bar.
    bool openChairFile(const QString &path);
    bool saveChairTo(const QString &path);
    /// Asks what to do with an unsaved chair only; true when it is fine to go on.
    bool maybeSaveChair();
    QStringList recentChairFiles() const;

    /// The autosave of the open patient and chair (its path can be changed before startSessionRecovery()).
    SessionRecovery *sessionRecovery() const { return m_recovery; }
    /// Offers to restore what a previous run left in the recovery file (a message box "sessionRecoveryBox"),
    /// then autosaves from now on. True when something was restored.
    bool startSessionRecovery();
    /// What the window has open now, for the recovery file.
    SessionSnapshot sessionSnapshot() const;
    /// SIGTERM, logout: the work goes to the recovery file now, and nothing more is asked (the file stays).
    void saveSessionBeforeExit();
    /// Puts a recovered session in the tabs: the study and the chair with their paths and modified flags.
    void restoreSession(const SessionSnapshot &s);

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void buildUi();
    void buildMenus();
    void rebuildRecentMenu();
    void addRecentFile(const QString &path);
    void updateTitle();
    void showError(const QString &title, const QString &message);
    bool save();
    bool saveAs();
    void open();
    /// The export dialog's clinician fields (remembered in the settings); nullopt when cancelled.
    std::optional<ClinicianFields> askReportDetails();
    void exportReport();
    void exportChairReport();
    void exportPlot();
    void exportCsv();
    void importMeasured();
    void about();
    void newChair();
    void openChair();
    bool saveChair();
    bool saveChairAs();
    void rebuildRecentChairMenu();
    void addRecentChairFile(const QString &path);

    QTabWidget *m_tabs = nullptr;
    EenmTab *m_eenm = nullptr;
    WheelchairTab *m_wheelchair = nullptr;
    QMenu *m_recentMenu = nullptr;
    QMenu *m_recentChairMenu = nullptr;
    QLabel *m_designStatus = nullptr;
    SessionRecovery *m_recovery = nullptr; ///< kept across the language switch's rebuild
    bool m_exiting = false;                ///< saveSessionBeforeExit() was called
};

} // namespace rehab::widgets
