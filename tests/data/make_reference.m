% SPDX-License-Identifier: GPL-3.0-or-later
% Cross-checks the SciPy reference data (ref_*.csv) with Octave's control package: c2d and step responses.
%
% Run from the repository root:  octave --no-gui tests/data/make_reference.m
% It writes nothing; it prints the largest differences from the committed references and exits
% with status 1 when one exceeds 1e-9 (relative to the coefficient, or to max|y|, max|u|).
%
% The plant is discretized here by c2d(ss(G), Ts, 'zoh') of the control package (Octave's own
% realisation of G), and the loop is run with lsim() in two ways:
%  (a) the 2-DOF controller written in state space and closed around the plant by hand, as the
%      SciPy script does (this is the cross-check that must agree to 1e-9);
%  (b) the control package's interconnections: C_y the PID with derivative on the error, C_r the
%      setpoint path (C_r = C_y for derivative on the error, Kp + Ki Ts z/(z-1) on the
%      measurement), y/r = feedback(P, C_y) * C_r, u/r = feedback(1, C_y P) * C_r. Printed for
%      information: at Ts = 1e-4 these realisations lose up to about 1e-8.

pkg load control;
here = fileparts(mfilename('fullpath'));
if isempty(here)
  here = 'tests/data';
end

% --- c2d -----------------------------------------------------------------------------------------
f = fopen(fullfile(here, 'ref_c2d_zoh.csv'), 'r');
fgetl(f);
c = textscan(f, '%s %f %f %f %f %f %f %f %f %f %f %f %f %f %f %f %f', 'Delimiter', ',');
fclose(f);
[plant, beta, xi, wn, ts] = deal(c{1}, c{2}, c{3}, c{4}, c{5});
ref = [c{6} c{7} c{8} c{9}];       % b1 b0 a1 a0: the 50-digit ZOH rounded to double
scipy = [c{14} c{15} c{16} c{17}]; % SciPy's cont2discrete
worst_ref = 0; worst_scipy = 0; worst_at = '';
for i = 1:numel(plant)
  G = tf(beta(i) * wn(i)^2, [1, 2 * xi(i) * wn(i), wn(i)^2]);
  [num, den] = tfdata(c2d(G, ts(i), 'zoh'), 'v');
  num = [zeros(1, 3 - numel(num)), num] / den(1);
  den = den / den(1);
  got = [num(2), num(3), den(2), den(3)];
  d_ref = max(abs(got - ref(i, :)) ./ abs(ref(i, :)));
  d_scipy = max(abs(got - scipy(i, :)) ./ abs(scipy(i, :)));
  if d_ref > worst_ref
    worst_ref = d_ref; worst_at = sprintf('%s Ts=%g', plant{i}, ts(i));
  end
  worst_scipy = max(worst_scipy, d_scipy);
end
printf('c2d, %d cases: max relative difference Octave - reference (50-digit) %.3g (%s), Octave - SciPy %.3g\n', ...
       numel(plant), worst_ref, worst_at, worst_scipy);

% --- step responses ------------------------------------------------------------------------------
f = fopen(fullfile(here, 'ref_step_cases.csv'), 'r');
fgetl(f);
s = textscan(f, '%s %s %s %f %f %f %f %s %f %f %f %f %s %f %f %f %f %f', 'Delimiter', ',', 'EmptyValue', NaN);
fclose(f);
[case_id, beta, xi, wn, ts, kp, ki, kd, derivative, samples, ymax, umax] = ...
  deal(s{1}, s{4}, s{5}, s{6}, s{7}, s{10}, s{11}, s{12}, s{13}, s{15}, s{17}, s{18});

f = fopen(fullfile(here, 'ref_step_responses.csv'), 'r');
fgetl(f);
r = textscan(f, '%s %f %f %f', 'Delimiter', ',');
fclose(f);
[r_case, r_k, r_y, r_u] = deal(r{1}, r{2}, r{3}, r{4});
[~, ~, r_index] = unique([case_id; r_case]);
r_index = r_index(numel(case_id) + 1:end);
[~, ~, c_index] = unique(case_id);

tss = unique(ts);
worst_ts = zeros(size(tss));
worst_fb_ts = zeros(size(tss));
worst = 0; worst_case = '';
for i = 1:numel(case_id)
  T = ts(i);
  P = c2d(ss(tf(beta(i) * wn(i)^2, [1, 2 * xi(i) * wn(i), wn(i)^2])), T, 'zoh');
  n = samples(i);
  t = (0:n - 1)' * T;
  rows = find(r_index == c_index(i));
  k = r_k(rows) + 1;
  % (a) by hand in state space
  [Ap, Bp, Cp] = ssdata(P);
  if strcmp(derivative{i}, 'error')
    bc_r = [ki(i) * T; 1]; bc_y = -bc_r; cc = [1, -kd(i) / T];
    dc_r = kp(i) + ki(i) * T + kd(i) / T; dc_y = -dc_r;
  else
    bc_r = [ki(i) * T; 0]; bc_y = [-ki(i) * T; 1]; cc = [1, kd(i) / T];
    dc_r = kp(i) + ki(i) * T; dc_y = -(kp(i) + ki(i) * T) - kd(i) / T;
  end
  A = [Ap + Bp * dc_y * Cp, Bp * cc; bc_y * Cp, [1 0; 0 0]];
  B = [Bp * dc_r; bc_r];
  C = [Cp, zeros(1, 2); dc_y * Cp, cc];
  D = [0; dc_r];
  out = lsim(ss(A, B, C, D, T), ones(n, 1), t);
  d = max([max(abs(out(k, 1) - r_y(rows))) / ymax(i), max(abs(out(k, 2) - r_u(rows))) / umax(i)]);
  % (b) with feedback()
  Cy = ss(tf([kp(i) + ki(i) * T + kd(i) / T, -kp(i) - 2 * kd(i) / T, kd(i) / T], [1, -1, 0], T));
  if strcmp(derivative{i}, 'error')
    Cr = Cy;
  else
    Cr = ss(tf([kp(i) + ki(i) * T, -kp(i)], [1, -1], T));
  end
  y = lsim(feedback(P, Cy) * Cr, ones(n, 1), t);
  u = lsim(feedback(ss([], [], [], 1, T), Cy * P) * Cr, ones(n, 1), t);
  d_fb = max([max(abs(y(k) - r_y(rows))) / ymax(i), max(abs(u(k) - r_u(rows))) / umax(i)]);
  j = find(tss == T);
  worst_ts(j) = max(worst_ts(j), d);
  worst_fb_ts(j) = max(worst_fb_ts(j), d_fb);
  if d > worst
    worst = d; worst_case = case_id{i};
  end
end
for j = 1:numel(tss)
  printf(['step responses at Ts = %g: max |Octave - SciPy| / max|.| (y and u, stored samples): ' ...
          '(a) state space %.3g, (b) feedback() %.3g\n'], tss(j), worst_ts(j), worst_fb_ts(j));
end
printf('step responses, %d cases: max (a) %.3g (%s)\n', numel(case_id), worst, worst_case);
if worst_ref > 1e-9 || worst > 1e-9
  printf('FAILED: a difference exceeds 1e-9\n');
  exit(1);
end
