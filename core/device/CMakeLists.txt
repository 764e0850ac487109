# SPDX-License-Identifier: GPL-3.0-or-later
# core/device: the PIC18F4520 stimulator's serial dialogue, the serial link, the audit log.
target_sources(rehab_core PRIVATE
  pic18_config.cpp
  readout_parser.cpp
  pic18_protocol.cpp
  serial_link.cpp
  pic18_session.cpp
  pic18_readback.cpp
  audit_log.cpp
  crc16.cpp
  dsp_protocol.cpp
  dsp_engine.cpp
  dsp_session.cpp
  link_worker.cpp
  devsim_registry.cpp
  dsp_monitor.cpp
)
# serial_link.h exposes QSerialPort's enums in SerialSettings.
target_link_libraries(rehab_core PUBLIC Qt6::SerialPort)
