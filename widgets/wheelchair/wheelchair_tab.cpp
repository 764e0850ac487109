// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair tab: the chair's parameters beside its views (speed loops, motion, sip-and-puff, device).
#include "widgets/wheelchair/wheelchair_tab.h"

#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/chair_panel.h"
#include "widgets/wheelchair/profile_panel.h"
#include "widgets/wheelchair/motion_view.h"
#include "widgets/wheelchair/sip_puff_view.h"
#include "widgets/device/dsp_panel.h"
#include "widgets/wheelchair/speed_loop_view.h"
#include "widgets/spin_box.h"

#include <QHBoxLayout>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>

namespace rehab::widgets {

WheelchairTab::WheelchairTab(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("wheelchairTab"));
    m_document = new ChairDocument(this);

    auto *side = new QWidget;
    m_sideColumn = new QVBoxLayout(side);
    m_sideColumn->setContentsMargins(0, 0, 0, 0);
    // The chair's parameter panels are added to m_sideColumn here.
    auto *chairPanel = new ChairPanel(m_document, side);
    m_sideColumn->addWidget(chairPanel);
    connect(chairPanel, &ChairPanel::statusMessage, this, &WheelchairTab::statusMessage);
    auto *profilePanel = new ProfilePanel(m_document, side);
    m_sideColumn->addWidget(profilePanel);
    connect(profilePanel, &ProfilePanel::statusMessage, this, &WheelchairTab::statusMessage);
    m_sideColumn->addStretch(1);
    auto *scroll = new QScrollArea;
    scroll->setObjectName(QStringLiteral("chairParametersScroll"));
    scroll->setWidget(side);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // One width in every view and state: the device view's texts (connection, telemetry) must not move the
    // splitter and squeeze the chair's parameters. As wide as they need, plus the vertical scroll bar.
    side->ensurePolished();
    scroll->setFixedWidth(side->sizeHint().width() + scroll->verticalScrollBar()->sizeHint().width());

    m_views = new QTabWidget;
    m_views->setObjectName(QStringLiteral("wheelchairViews"));
    // The views are added to m_views here, in this order: speed loops, motion, sip-and-puff, device.
    m_views->addTab(new SpeedLoopView(m_document), tr("Speed loops"));
    auto *motion = new MotionView(m_document, this);
    connect(motion, &MotionView::statusMessage, this, &WheelchairTab::statusMessage);
    m_views->addTab(motion, tr("Motion"));
    m_views->addTab(new SipPuffView(m_document, m_views), tr("Sip-and-puff"));
    auto *device = new DspPanel(m_document);
    connect(device, &DspPanel::statusMessage, this, &WheelchairTab::statusMessage);
    m_views->addTab(device, tr("Device"));

    auto *split = new QSplitter(Qt::Horizontal);
    split->addWidget(scroll);
    split->addWidget(m_views);
    split->setStretchFactor(0, 0);
    split->setStretchFactor(1, 1);
    split->setSizes({360, 1080});
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(split);
    // every field of the tab takes the wheel only when focused; the wheel scrolls the panels
    guardWheelIn(this);
}

} // namespace rehab::widgets
