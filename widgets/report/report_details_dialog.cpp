// SPDX-License-Identifier: GPL-3.0-or-later
// The export dialog's clinician fields (prepared by, clinic, session date), remembered in the settings.
#include "widgets/report/report_details_dialog.h"

#include <QDateEdit>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSettings>
#include <QVBoxLayout>

namespace rehab::widgets {

namespace {
constexpr const char *PreparedByKey = "report/preparedBy";
constexpr const char *ClinicKey = "report/clinic";
constexpr int MaxFieldLength = 120;
constexpr int MinimumWidthPx = 460;
} // namespace

ClinicianFields clinicianFieldsFromSettings()
{
    const QSettings settings;
    ClinicianFields f;
    f.preparedBy = settings.value(QLatin1String(PreparedByKey)).toString();
    f.clinic = settings.value(QLatin1String(ClinicKey)).toString();
    f.sessionDate = QDate::currentDate();
    return f;
}

void saveClinicianFields(const ClinicianFields &fields)
{
    QSettings settings;
    settings.setValue(QLatin1String(PreparedByKey), fields.preparedBy.trimmed());
    settings.setValue(QLatin1String(ClinicKey), fields.clinic.trimmed());
}

ReportDetailsDialog::ReportDetailsDialog(const ClinicianFields &fields, QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("reportDetailsDialog"));
    setWindowTitle(tr("Report details"));
    setMinimumWidth(MinimumWidthPx); // room for a full name and a clinic's name
    auto *layout = new QVBoxLayout(this);
    auto *intro = new QLabel(tr("These go on the report for the patient's record, above the signature line."), this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto *form = new QFormLayout;
    m_preparedBy = new QLineEdit(fields.preparedBy, this);
    m_preparedBy->setObjectName(QStringLiteral("preparedByEdit"));
    m_preparedBy->setMaxLength(MaxFieldLength);
    m_preparedBy->setPlaceholderText(tr("name of the clinician or engineer"));
    form->addRow(tr("&Prepared by:"), m_preparedBy);
    m_clinic = new QLineEdit(fields.clinic, this);
    m_clinic->setObjectName(QStringLiteral("clinicEdit"));
    m_clinic->setMaxLength(MaxFieldLength);
    form->addRow(tr("&Clinic:"), m_clinic);
    m_sessionDate = new QDateEdit(fields.sessionDate.isValid() ? fields.sessionDate : QDate::currentDate(), this);
    m_sessionDate->setObjectName(QStringLiteral("sessionDateEdit"));
    m_sessionDate->setCalendarPopup(true);
    m_sessionDate->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
    form->addRow(tr("&Session date:"), m_sessionDate);
    layout->addLayout(form);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->setObjectName(QStringLiteral("reportDetailsButtons"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

ClinicianFields ReportDetailsDialog::fields() const
{
    return {m_preparedBy->text().trimmed(), m_clinic->text().trimmed(), m_sessionDate->date()};
}

} // namespace rehab::widgets
