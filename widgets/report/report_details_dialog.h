// SPDX-License-Identifier: GPL-3.0-or-later
// The export dialog's clinician fields (prepared by, clinic, session date), remembered in the settings.
#pragma once

#include "widgets/report/report_layout.h"

#include <QDialog>

class QDateEdit;
class QLineEdit;

namespace rehab::widgets {

/// Prepared by and clinic as last entered (QSettings); the session date is today.
ClinicianFields clinicianFieldsFromSettings();
/// Remembers prepared by and clinic for the next report (the session date is not remembered).
void saveClinicianFields(const ClinicianFields &fields);

class ReportDetailsDialog : public QDialog {
    Q_OBJECT
public:
    explicit ReportDetailsDialog(const ClinicianFields &fields, QWidget *parent = nullptr);
    ClinicianFields fields() const;

private:
    QLineEdit *m_preparedBy = nullptr;
    QLineEdit *m_clinic = nullptr;
    QDateEdit *m_sessionDate = nullptr;
};

} // namespace rehab::widgets
