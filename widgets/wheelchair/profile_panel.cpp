// SPDX-License-Identifier: GPL-3.0-or-later
// The chair's driving profiles in the wheelchair tab: pick, add, duplicate, rename, delete, the attendant mark, braking.
#include "widgets/wheelchair/profile_panel.h"

#include "core/wheelchair/chair_study.h"
#include "widgets/spin_box.h"
#include "widgets/wheelchair/chair_document.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <cmath>

namespace rehab::widgets {

using namespace rehab::wheelchair;

namespace {
QString profileMetres(double m)
{
    return QLocale().toString(m, 'f', 2);
}

void showInBox(CheckedSpinBox *box, double value)
{
    if (box->isAcceptable() && std::abs(box->value() - value) <= 0.5 * std::pow(10.0, -box->decimals()))
        return;
    const QSignalBlocker block(box);
    box->setValue(value);
}

double takenFromBox(const CheckedSpinBox *box, double now)
{
    return !box->isAcceptable() || std::abs(box->value() - now) <= 0.5 * std::pow(10.0, -box->decimals()) ? now : box->value();
}
} // namespace

ProfilePanel::ProfilePanel(ChairDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
{
    setObjectName(QStringLiteral("profilePanel"));
    auto *outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto *box = new QGroupBox(tr("Driving profiles"), this);
    box->setObjectName(QStringLiteral("profilesGroup"));
    outer->addWidget(box);
    auto *form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);

    m_list = new QComboBox(box);
    m_list->setObjectName(QStringLiteral("profileCombo"));
    m_list->setToolTip(tr("The profile picked here is the active one: the command speeds, ramps and decoder fields edit "
                          "it, the simulations drive with it and the push sends it to the chair."));
    form->addRow(tr("Acti&ve profile:"), m_list);
    auto *buttons = new QHBoxLayout;
    m_add = new QPushButton(tr("Add"), box);
    m_add->setObjectName(QStringLiteral("addProfileButton"));
    m_duplicate = new QPushButton(tr("Duplicate"), box);
    m_duplicate->setObjectName(QStringLiteral("duplicateProfileButton"));
    m_delete = new QPushButton(tr("Delete"), box);
    m_delete->setObjectName(QStringLiteral("deleteProfileButton"));
    for (QPushButton *b : {m_add, m_duplicate, m_delete})
        buttons->addWidget(b);
    form->addRow(buttons);
    m_name = new QLineEdit(box);
    m_name->setObjectName(QStringLiteral("profileNameEdit"));
    m_name->setMaxLength(MaxProfileNameLength);
    form->addRow(tr("&Name:"), m_name);
    m_attendant = new QCheckBox(tr("For the &attendant"), box);
    m_attendant->setObjectName(QStringLiteral("attendantCheck"));
    m_attendant->setToolTip(tr("Mark this profile as the attendant's (at most one profile)."));
    form->addRow(m_attendant);
    m_decel = makeSpinBox(box, "decelerationSpin", MinProfileRampMS2, MaxProfileRampMS2, 2, 0.05, tr(" m/s²"));
    m_decel->setToolTip(tr("The ramp on the speed while it shrinks, braking included (%1 to %2 m/s²).")
                            .arg(QLocale().toString(MinProfileRampMS2), QLocale().toString(MaxProfileRampMS2)));
    form->addRow(tr("&Deceleration:"), m_decel);
    m_tremor = makeSpinBox(box, "tremorDampingSpin", 0.0, 100.0, 0, 5.0, tr(" %"));
    m_tremor->setToolTip(tr("A low-pass on the command against tremor: 100 % is a 1 s time constant. Stronger damping, "
                            "longer stopping distance."));
    form->addRow(tr("&Tremor damping:"), m_tremor);
    m_hard = makeSpinBox(box, "hardThresholdSpin", 0.0, MaxSensorFullScaleHpa, 1, 0.5, tr(" hPa"));
    m_hard->setToolTip(tr("A puff or sip above this pressure stops the chair at once; 0: no hard level."));
    form->addRow(tr("&Hard threshold:"), m_hard);
    m_limit = makeSpinBox(box, "brakingLimitSpin", MinBrakingLimitM, MaxBrakingLimitM, 2, 0.05, tr(" m"));
    m_limit->setToolTip(tr("The largest stopping distance allowed from the profile's top speeds; a push over it asks "
                           "for a confirmation."));
    form->addRow(tr("&Braking limit:"), m_limit);
    m_braking = new QLabel(box);
    m_braking->setObjectName(QStringLiteral("profileBrakingLabel"));
    m_braking->setWordWrap(true);
    form->addRow(m_braking);
    m_problem = new QLabel(box);
    m_problem->setObjectName(QStringLiteral("profileProblemLabel"));
    m_problem->setWordWrap(true);
    m_problem->setStyleSheet(QStringLiteral("color:#c02020"));
    form->addRow(m_problem);

    refresh();
    connect(m_list, &QComboBox::activated, this, [this](int index) {
        ChairSetup s = m_document->setup();
        if (index == s.profiles.active || !selectProfile(s, index))
            return;
        setProfiles(s, tr("Driving with profile \"%1\".").arg(s.profiles.activeProfile().name));
    });
    connect(m_add, &QPushButton::clicked, this, [this] { addProfile(false); });
    connect(m_duplicate, &QPushButton::clicked, this, [this] { addProfile(true); });
    connect(m_delete, &QPushButton::clicked, this, [this] { deleteActive(); });
    connect(m_name, &QLineEdit::textEdited, this, &ProfilePanel::commitName);
    connect(m_attendant, &QCheckBox::toggled, this, [this](bool on) {
        ChairSetup s = m_document->setup();
        s.profiles.attendant = on ? s.profiles.active : (s.profiles.attendant == s.profiles.active ? -1 : s.profiles.attendant);
        setProfiles(s, QString());
    });
    for (CheckedSpinBox *b : {m_decel, m_tremor, m_hard, m_limit})
        connect(b, &QDoubleSpinBox::valueChanged, this, &ProfilePanel::commitFields);
    connect(m_document, &ChairDocument::setupChanged, this, [this] {
        if (!m_committing)
            refresh();
        updateBraking();
    });
    guardWheelIn(this);
}

void ProfilePanel::setProfiles(ChairSetup s, const QString &message)
{
    m_committing = true;
    m_document->setSetup(s);
    m_committing = false;
    refresh();
    if (!message.isEmpty())
        emit statusMessage(message);
}

void ProfilePanel::refresh()
{
    const ChairSetup &s = m_document->setup();
    {
        const QSignalBlocker block(m_list);
        m_list->clear();
        for (std::size_t i = 0; i < s.profiles.profiles.size(); ++i) {
            const QString name = s.profiles.profiles[i].name;
            m_list->addItem(int(i) == s.profiles.attendant ? tr("%1 (attendant)").arg(name) : name);
        }
        m_list->setCurrentIndex(s.profiles.active);
    }
    const DrivingProfile p = activeProfileOf(s);
    if (m_name->text() != p.name) {
        const QSignalBlocker block(m_name);
        m_name->setText(p.name);
    }
    {
        const QSignalBlocker block(m_attendant);
        m_attendant->setChecked(s.profiles.attendant == s.profiles.active);
    }
    showInBox(m_decel, p.decelerationMS2);
    showInBox(m_tremor, p.tremorDampingPercent);
    showInBox(m_hard, p.pressure.hardThresholdHpa);
    showInBox(m_limit, p.brakingLimitM);
    m_add->setEnabled(int(s.profiles.profiles.size()) < MaxProfiles);
    m_duplicate->setEnabled(int(s.profiles.profiles.size()) < MaxProfiles);
    m_delete->setEnabled(s.profiles.profiles.size() > 1);
    updateBraking();
}

void ProfilePanel::updateBraking()
{
    const ChairSetup &s = m_document->setup();
    const DrivingProfile p = activeProfileOf(s);
    QStringList problems;
    if (auto e = validateDrivingProfile(p))
        problems << *e;
    m_problem->setText(problems.join(QLatin1Char('\n')));
    m_problem->setVisible(!problems.isEmpty());
    if (!problems.isEmpty()) {
        m_braking->clear();
        return;
    }
    const BrakingCheckResult b = profileBrakingCheck(s, p);
    if (!b.ok()) {
        m_braking->setText(b.error);
        m_braking->setStyleSheet(QStringLiteral("color:#c02020"));
        return;
    }
    const QString text = tr("Stops in %1 m from %2 m/s forward and %3 m from %4 m/s in reverse; limit %5 m.")
                             .arg(profileMetres(b.forward.stoppingDistanceM), QLocale().toString(std::abs(b.forward.speedAtCommandMS), 'f', 2),
                                  profileMetres(b.reverse.stoppingDistanceM), QLocale().toString(std::abs(b.reverse.speedAtCommandMS), 'f', 2),
                                  profileMetres(b.limitM));
    m_braking->setText(b.overLimit() ? tr("Over the braking limit: %1").arg(text) : text);
    m_braking->setStyleSheet(b.overLimit() ? QStringLiteral("color:#c02020; font-weight:bold") : QStringLiteral("color:#206020"));
    m_braking->setProperty("overLimit", b.overLimit());
}

void ProfilePanel::commitFields()
{
    ChairSetup s = m_document->setup();
    DrivingProfile &p = s.profiles.activeProfile();
    p = activeProfileOf(s);
    p.decelerationMS2 = takenFromBox(m_decel, p.decelerationMS2);
    p.tremorDampingPercent = takenFromBox(m_tremor, p.tremorDampingPercent);
    p.pressure.hardThresholdHpa = takenFromBox(m_hard, p.pressure.hardThresholdHpa);
    p.brakingLimitM = takenFromBox(m_limit, p.brakingLimitM);
    m_committing = true;
    m_document->setSetup(s);
    m_committing = false;
}

void ProfilePanel::commitName()
{
    ChairSetup s = m_document->setup();
    const QString name = m_name->text();
    for (std::size_t i = 0; i < s.profiles.profiles.size(); ++i)
        if (int(i) != s.profiles.active && s.profiles.profiles[i].name.trimmed().toCaseFolded() == name.trimmed().toCaseFolded()) {
            m_problem->setText(tr("Another profile is named \"%1\": the name is not used.").arg(name));
            m_problem->setVisible(true);
            return;
        }
    if (name.trimmed().isEmpty()) {
        m_problem->setText(tr("A driving profile needs a name."));
        m_problem->setVisible(true);
        return;
    }
    s.profiles.activeProfile().name = name;
    m_committing = true;
    m_document->setSetup(s);
    m_committing = false;
    const QSignalBlocker block(m_list);
    m_list->setItemText(s.profiles.active, s.profiles.attendant == s.profiles.active ? tr("%1 (attendant)").arg(name) : name);
}

void ProfilePanel::addProfile(bool duplicate)
{
    ChairSetup s = m_document->setup();
    if (int(s.profiles.profiles.size()) >= MaxProfiles)
        return;
    DrivingProfile p = duplicate ? activeProfileOf(s) : defaultDrivingProfile();
    const QString base = duplicate ? tr("%1 (copy)").arg(p.name) : tr("Profile %1").arg(s.profiles.profiles.size() + 1);
    p.name = base.left(MaxProfileNameLength);
    for (int n = 2; s.profiles.indexOf(p.name) >= 0; ++n)
        p.name = tr("%1 %2").arg(base.left(MaxProfileNameLength - 3)).arg(n);
    s.profiles.profiles.push_back(p);
    selectProfile(s, int(s.profiles.profiles.size()) - 1);
    setProfiles(s, tr("Added profile \"%1\"; it is the active one.").arg(p.name));
}

void ProfilePanel::deleteActive(const std::function<bool(const QString &)> &confirm)
{
    ChairSetup s = m_document->setup();
    if (s.profiles.profiles.size() < 2)
        return;
    const QString name = s.profiles.activeProfile().name;
    const QString question = tr("Delete the driving profile \"%1\"?").arg(name);
    const bool yes = confirm ? confirm(question)
                             : QMessageBox::question(this, tr("Delete profile"), question, QMessageBox::Yes | QMessageBox::No,
                                                     QMessageBox::No)
                                   == QMessageBox::Yes;
    if (!yes)
        return;
    const int gone = s.profiles.active;
    s.profiles.profiles.erase(s.profiles.profiles.begin() + gone);
    if (s.profiles.attendant == gone)
        s.profiles.attendant = -1;
    else if (s.profiles.attendant > gone)
        --s.profiles.attendant;
    s.profiles.active = 0;
    applyProfile(s, s.profiles.activeProfile());
    setProfiles(s, tr("Deleted profile \"%1\"; \"%2\" is the active one.").arg(name, s.profiles.activeProfile().name));
}

} // namespace rehab::widgets
