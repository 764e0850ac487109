<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="pt_BR">
<context>
    <name>EenmTab</name>
    <message>
        <source>&amp;Design &amp;&amp; simulate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compute the PID gains and simulate the loop now (F5). This also happens by itself after every change.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add to c&amp;omparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep this response on the plots to compare it with other patients or designs (up to %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>C&amp;lear comparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the kept responses and the imported measurement from the plots.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset zoom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show all the data again (Ctrl+0, or double-click a plot).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gains copied to the clipboard.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Response kept for comparison (%1 of %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Imported %1 measured samples from %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no simulated response to export; fix the design first.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>EENM-PID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Design the digital PID of the neuromuscular electrical stimulator.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Designed and simulated in %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot design: see the results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a new patient with the average muscle parameters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open patient…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a patient file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the patient to its file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save patient &amp;as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the patient to a new file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import measured response (CSV)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+I</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overlay a measured force recording (columns t and y) on the plot.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;data (CSV)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the simulated t, r, y, u, u applied and e as CSV.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;plot…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Shift+E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the force plot as PNG, SVG or PDF.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;report (PDF)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the PDF report for the patient&apos;s record.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close the workbench.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Design &amp;&amp; simulate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compute the gains and simulate now.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Copy gains</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Shift+C</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy Kp, Ki, Kd, Ti, Td and Ts in the firmware&apos;s format.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset zoom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show all the data on the plots.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Add to comparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the current response on the plots for comparison.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>C&amp;lear comparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Shift+K</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the kept and measured responses from the plots.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About Rehab Control Workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Version and licence.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Untitled patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1[*] — Rehab Control Workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the patient file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the patient file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient has changes that are not saved. Save them before going on?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export the report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export the plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plot written to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export the data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data written to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import measured response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv *.txt);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot import the measurement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About Rehab Control Workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Rehab Control Workbench %1&lt;/b&gt;&lt;p&gt;Design, simulation and configuration of the digital PID of a neuromuscular electrical stimulator (EENM).&lt;/p&gt;&lt;p&gt;GPL-3.0-or-later. Plots by QCustomPlot.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>PatientPanel</name>
    <message>
        <source>Patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Custom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Muscle parameters measured by Law &amp; Shields (2006), thesis table 4.1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Preset:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient&apos;s name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;ID:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> N·s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Static gain β of the muscle: force per unit of stimulus, 0.001 to %1 N·s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Static gain &amp;β:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Damping ratio ξ of the muscle response, 0.001 to %1 (below 1: oscillatory).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Damping &amp;ξ:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> rad/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Natural frequency ωn of the muscle, 0.001 to %1 rad/s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Natural frequency ω&amp;n:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The muscle force model G(s) = β ωn² / (s² + 2 ξ ωn s + ωn²) (thesis eq. 1.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes (session, electrode placement, ...)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N&amp;otes:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ResponsePlot</name>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to reset the view.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rehab Control Workbench plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown image type &quot;%1&quot;: use a file name ending in .png, .svg or .pdf.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not write the plot to %1; check that the folder exists and is writable.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ResultsPanel</name>
    <message>
        <source>PID gains (as sent to the stimulator)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Proportional gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ki</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Integral gain [1/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kd</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Derivative gain [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ti</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Integral time Ti = Kp/Ki [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Td</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Derivative time Td = Kd/Kp [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sampling time as sent to the stimulator [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy Kp, Ki, Kd, Ti, Td and Ts to the clipboard (Ctrl+Shift+C).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated step response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Digital implementation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy %1 to the clipboard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No design:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not simulated:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The PID gains were computed. The simulated settling time is %1 s for the %2 % criterion.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The PID gains were computed, but the simulated response does not settle within %1 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rise time (%1-%2 %)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settling time (±%1 %)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not settled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overshoot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Final value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Steady-state error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Force signal range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Controller output range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A/D bits needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (exactly %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>log2(range / precision), thesis eq. 2.7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>D/A bits needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>log2(range × static gain / precision), thesis eq. 2.8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Word length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 bits (%2 = 2^%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The smallest of Kp, Ki, Kd and Ki·Ts needs ceil(−log2) mantissa bits plus a sign bit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Timer 0 increments N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N = Ts × f / 4, loaded as 65536 − N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prescaler / T0CON code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1:%1 / %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The firmware writes T0CON = 0x80 + code.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Real sampling period</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Timer 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No warnings: the design can be sent to the stimulator.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SpecPanel</name>
    <message>
        <source>Specifications of the digital PID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> MHz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clock of the microcontroller, 0.001 to 1000 MHz (the PIC18F4520 board: 40 MHz).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Clock:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sampling time Ts of the controller, up to 10 s (thesis: 0.001 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sampling &amp;time Ts:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settling time the design aims at (thesis: 3 or 4 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Desired &amp;settling time:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z-plane: the EENM-PID program&apos;s design, the PID&apos;s zeros cancel the muscle&apos;s poles. Analog: the closed loop&apos;s poles are placed at (s + αω)(s² + 2ξωs + ω²).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Method:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z-plane: damping factor ψ of the EENM-PID program (1 in the thesis), 0.01 to 10.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ψ (z-plane):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analog: overshoot allowed, 0 to 99 %; gives the damping ξ of the closed loop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overshoot (analog):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analog: weight α of the third pole (s + αω), 0.01 to 1000.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α (analog):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Output precision wanted, as a percentage of the setpoint; sizes the converters (thesis: 1 %).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Precision:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ideal (as the design assumes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Firmware (PIC18F4520 as programmed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Custom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ideal: no converters, double precision, derivative on the error. Firmware: the 10-bit converters, 32-bit float, derivative on the measurement, the gains as the firmware reads them and the timer&apos;s real period.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pr&amp;eset:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated time, 0.01 to 1000 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Duration:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step of the reference, in volts of the force signal (1 V in the thesis).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set&amp;point:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The z-plane design assumes the derivative on the error; the firmware takes it on the measurement, which avoids the kick at the step.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deri&amp;vative:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number format of the controller&apos;s computations.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Arithmetic:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gains as the firmware reads them (5 digits)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Round Ts and the gains to the 11 characters sent to the stimulator.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample at the timer&apos;s real period</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the muscle at the period Timer 0 really produces, which may differ from Ts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A/D</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulate the A/D converter that reads the force sensor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A/D resolution, 1 to 24 bits (PIC18F4520: 10).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lowest voltage the A/D reads.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Highest voltage the A/D reads.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>D/A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulate the D/A converter that drives the stimulator.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>D/A resolution, 1 to 24 bits (the board: 10).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lowest voltage of the D/A output.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Highest voltage of the D/A output.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Converters:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the D/A does with a value beyond its range. The firmware does not clamp: the code wraps around and the output jumps.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>D/A out of range:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settling band for the settling time, 0.1 to 20 % of the final value (2 % by default; the thesis quotes 1 %).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settling &amp;band:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::control</name>
    <message>
        <source>%1: bits must be between 1 and 32 (got %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the range must be finite with its upper end above its lower end (got %2 .. %3 V).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sampling time Ts must be a positive number of seconds (got %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The real sampling period must be positive, or 0 for Ts (got %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration must be a positive number of seconds (got %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration %1 s at a sampling period of %2 s needs more than 50 million samples; shorten the duration or lengthen Ts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The setpoint must be a finite number (got %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The gains Kp, Ki and Kd must be finite numbers.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The actuator limits must have the maximum above the minimum.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::eenm</name>
    <message>
        <source>DANGER: the controller asked for %1 V, outside the D/A range, and the firmware&apos;s code wrapped around (first at t = %2 s, %3 samples in all): the stimulator output jumps to the opposite end. Widen the D/A range, lower the gains, use the derivative on the measurement, or ask for a longer settling time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The controller output went beyond the D/A range for %1 samples and was held at its limit; the response is slower than designed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The stimulator output was at its limit for %1 samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The force signal left the A/D range for %1 samples; widen the A/D range.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The simulated loop is unstable: its output grew without bound. Do not use these gains.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = %2 needs %3 bits of mantissa, more than IEEE single precision has: the firmware will lose it to rounding.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The A/D has %1 bits; %2 are needed for a precision of %3 % of the setpoint.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The D/A has %1 bits; %2 are needed for a precision of %3 % of the setpoint.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The loop could not be simulated for this plant.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The response has not settled within the %1 s simulated; simulate longer or check the design.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Average patient (EENM-PID program)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient 1 (Law &amp; Shields 2006)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient 2 (Law &amp; Shields 2006)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient 3 (Law &amp; Shields 2006)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient 4 (Law &amp; Shields 2006)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 must be a number above 0 and at most %2%3 (got %4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The clock must be above 0 and at most 1000 MHz (got %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ts must be a positive number of seconds (got %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ts = %1 s is too long for Timer 0 at %2 MHz: even the 1:256 prescaler reaches only %3 s. Use a shorter Ts or a slower clock.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ts = %1 s is shorter than one Timer 0 increment at %2 MHz (%3 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Timer 0 cannot make exactly Ts = %1 s at %2 MHz: it will sample every %3 s (%4 % off). The controller still computes with Ts = %1 s; choose a Ts that is a whole number of %5 s steps to remove the mismatch.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A gain came out negative (Kp %1, Ki %2, Kd %3): this specification cannot be met with this method for this patient. Ask for a longer settling time, or use the z-plane method.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The plant could not be discretized at Ts = %1 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The discretized plant has a zero at the target pole; change Ts or the settling time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ts must be a sampling time above 0 and at most 10 s (got %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The settling time must be above 0 and at most 10000 s (got %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The settling time %1 s is shorter than %2 samples of Ts = %3 s; ask for at least %4 s or a shorter Ts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>psi must be above 0 and at most 10 (got %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The overshoot must be at least 0 % and below 100 % (got %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>alpha must be above 0 and at most 1000 (got %1).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::io</name>
    <message>
        <source>Line %1 of the CSV has a cell that is not a finite number: &quot;%2&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The CSV has %1 columns; at least %2 are needed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Line %1 of the CSV has %2 columns where the first data line has %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The CSV has no data rows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open %1: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is larger than 512 MiB; split the recording.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save %1: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is not a patient file: the JSON is malformed (%1 at byte %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is not a patient file of Rehab Control Workbench (no &quot;format&quot;: &quot;%1&quot;).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This patient file was written by a newer version of Rehab Control Workbench (file format %1; this version reads up to %2). Update the program to open it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This patient file has no valid format version.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient file has no number for &quot;%1&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient file holds invalid parameters: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the patient file %1: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is too large to be a patient file.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::widgets</name>
    <message>
        <source>The stimulator output would jump from one extreme to the other.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The loop is unstable: the force would grow out of control.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>These gains cannot be sent to the stimulator: one of them is negative.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The microcontroller cannot sample at exactly the requested period.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The microcontroller&apos;s timer cannot produce this sampling period.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The stimulator output reaches its limit: the response is slower than designed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The force signal goes beyond what the sensor input can measure.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The converter is too coarse for the precision asked for.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A gain is too small for the microcontroller&apos;s number format.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The force has not settled by the end of the simulation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Digital, z-plane pole-zero cancellation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analog pole placement (Astrom &amp; Hagglund)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>on the error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>on the measurement (as the firmware)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>double precision (64 bits)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>single precision (32-bit float, as the PIC)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wraps around (as the firmware)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>held at the limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>negative (%1): cannot be sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not representable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Final value y_f: the last sample of the simulated response.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rise time: from the first crossing of %1 % to the first crossing of %2 % of the way from the start to y_f, interpolated between samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settling time: the first instant after which every sample stays within ±%1 % of y_f (relative to the change from the start to y_f).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overshoot: (peak − y_f) / (y_f − start) × 100 %, and 0 when the peak does not exceed y_f.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Steady-state error: setpoint − y_f.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z-plane</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>analog</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 · %2, te = %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Force signal y [V]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settling band ±%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Setpoint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y(t): %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rise time %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settling time %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak %1 V (%2 % overshoot)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Controller output u [V]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>D/A range %1 .. %2 V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>D/A lower limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stimulator output after the D/A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>u(t): PID output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not simulated (ideal)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 bits over %2 .. %3 V, code offset %4, out of range: %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write the report to %1: %2. Choose another folder.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(no name)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EENM-PID report: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot start the PDF for %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rehab Control Workbench %1 · %2 · %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EENM-PID report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Digital PID for neuromuscular electrical stimulation · %1 · Rehab Control Workbench %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Static gain β</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 N·s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Damping ξ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Natural frequency ωn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 rad/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Muscle model G(s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>β ωn² / (s² + 2 ξ ωn s + ωn²) = %1 / (s² + %2 s + %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specifications and method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Microcontroller clock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 MHz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sampling time Ts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Desired settling time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Design method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Method parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ψ = %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>overshoot %1 %, α = %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Precision for sizing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 % of the setpoint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s, step of %2 V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Derivative</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arithmetic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A/D converter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>D/A converter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gains as the firmware reads them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sampling at the timer&apos;s real period</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settling band</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>±%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PID gains</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1    (%2%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ki</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> 1/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kd</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ti = Kp/Ki</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Td = Kd/Kp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The first column is the 11-character form the stimulator&apos;s firmware receives; the value in parentheses is the full-precision result.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No design: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated step response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rise time (%1-%2 %)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settling time (±%1 %)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not settled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overshoot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Final value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Steady-state error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Force signal range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 to %2 V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Controller output range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Definitions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Digital implementation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A/D bits needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (log2(range / precision) = %2, thesis eq. 2.7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>D/A bits needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (log2(range × static gain / precision) = %2, thesis eq. 2.8)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Word length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 bits: the smallest value %2 = %3 = 2^%4 needs %5 mantissa bits plus a sign bit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fits 32-bit float</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Timer 0 increments N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prescaler / T0CON code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1:%1 / %2 (T0CON = 0x80 + code)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Real sampling period</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Timer 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No warnings: the design can be sent to the stimulator.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure 1. Force signal y(t) of the simulated digital loop, with the setpoint, the settling band and the rise-time, settling-time and peak markers.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure 2. Controller output u(t) with the D/A converter&apos;s range.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Configuration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Software version</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SHA-256 of the configuration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The SHA-256 identifies every input of this study (patient, specifications, method and simulation options); the same configuration always gives the same digest.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not finish the PDF for %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::widgets::MainWindow</name>
    <message>
        <source>Patient files (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::widgets::PageFlow</name>
    <message>
        <source>Page %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::widgets::SpecPanel</name>
    <message>
        <source> bits</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
