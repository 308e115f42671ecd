% Cross-checking from MATLAB or Octave: read a golden trace, call `rcac eval`, compare.
%
%   octave-cli --no-gui crosscheck.m                 (from this directory; rcac on PATH or RCAC set)
%   matlab -batch crosscheck                         (the same file; jsonencode/jsondecode need R2016b+)
%
% What it shows (docs/CROSS_CHECK.md, "MATLAB and Octave"):
%   1. reading a golden trace.csv ('#' comment lines, a header, decimal values) into a matrix;
%   2. your own code for one component, here the eigenangle (A.36) and the performance variable
%      z = [omega_tilde; S; s] (A.20-A.23), checked against the trace and against `rcac eval`;
%   3. calling `rcac eval` with a JSON request and reading its JSON response.
% Set WRONG_VARIANT=1 in the environment to flip the sign of S in your z: the check must then fail.
1;  % a script file that defines functions (Octave)

function T = read_trace(path)
  % A trace: '#' lines are comments, then a header line, then one row per sample k.
  lines = strsplit(fileread(path), "\n");
  lines = lines(~cellfun(@isempty, lines));
  lines = lines(~strncmp(lines, "#", 1));
  T.columns = strsplit(strtrim(lines{1}), ",");
  n = numel(lines) - 1;
  T.data = zeros(n, numel(T.columns));
  for i = 1:n
    T.data(i, :) = str2double(strsplit(strtrim(lines{i + 1}), ","));  % double nearest each decimal
  end
end

function v = col(T, name)
  j = find(strcmp(T.columns, name));
  if isempty(j), error("no column %s", name); end
  v = T.data(:, j);
end

function R = rotation(angle_deg, axis)
  % R(phi, xi) = cos(phi) I + (1 - cos(phi)) xi xi' + sin(phi) xi^x  (docs/MODEL.md)
  xi = axis(:) / norm(axis);
  X = [0 -xi(3) xi(2); xi(3) 0 -xi(1); -xi(2) xi(1) 0];
  p = angle_deg * pi / 180;
  R = cos(p) * eye(3) + (1 - cos(p)) * (xi * xi') + sin(p) * X;
end

function z = my_performance(R_B, omega, R_C, omega_C, a, wrong)
  % Your implementation, from docs/MODEL.md section 3: R~ = R_C' R_B (A.18),
  % omega~ = omega - R~' omega_C (A.20), S = sum_i a_i (R~' e_i) x e_i (A.21), s = tr(A - A R~) (A.22),
  % z = [omega~; S; s] (A.23), A = diag(a).
  Rt = R_C' * R_B;
  wt = omega - Rt' * omega_C;
  S = zeros(3, 1);
  E = eye(3);
  for i = 1:3
    S = S + a(i) * cross(Rt' * E(:, i), E(:, i));
  end
  if wrong, S = -S; end
  A = diag(a);
  z = [wt; S; trace(A - A * Rt)];
end

function phi = my_eigenangle_deg(R_B, R_C)
  % (A.36) as atan2(|vee(R~)|, (tr R~ - 1)/2): acos((tr R~ - 1)/2) loses half the digits near 0.
  Rt = R_C' * R_B;
  v = 0.5 * [Rt(3, 2) - Rt(2, 3); Rt(1, 3) - Rt(3, 1); Rt(2, 1) - Rt(1, 2)];
  phi = atan2(norm(v), (trace(Rt) - 1) / 2) * 180 / pi;
end

function response = rcac_eval(rcac, request)
  % One `rcac eval` call: the request as JSON in a file, the response as one JSON line.
  f = [tempname() ".json"];
  fid = fopen(f, "w"); fprintf(fid, "%s", jsonencode(request)); fclose(fid);
  [status, out] = system(sprintf('"%s" eval --path fast --request "%s"', rcac, f));
  delete(f);
  if status ~= 0, error("rcac eval failed (%d): %s", status, out); end
  response = jsondecode(out);
end

% ---------------------------------------------------------------- the script
here = fileparts(mfilename("fullpath"));
rcac = getenv("RCAC");
if isempty(rcac), rcac = "rcac"; end
golden = getenv("GOLDEN");
if isempty(golden), golden = fullfile(here, "..", "..", "golden", "nominal", "trace.csv"); end
wrong = strcmp(getenv("WRONG_VARIANT"), "1");

T = read_trace(golden);
printf("%s: %d samples, %d columns\n", golden, rows(T.data), numel(T.columns));
R_C = rotation(-150, [1 1 1]);  % the nominal command (scenario 'nominal', docs/MODEL.md section 7)
a = [1; 2; 3];                  % the nominal a_i (rcac scenario show nominal)
worst_z = 0; worst_phi = 0; worst_eval = 0;
for k = [0 1 10 100 250 500]
  i = k + 1;
  R_B = reshape(T.data(i, 3:11), 3, 3)';        % R_B_11 R_B_12 ... row by row
  omega_meas = [col(T, "omega_meas_1_rad_s")(i); col(T, "omega_meas_2_rad_s")(i); col(T, "omega_meas_3_rad_s")(i)];
  z_trace = arrayfun(@(j) col(T, sprintf("z_%d", j))(i), (1:7)');
  z_mine = my_performance(R_B, omega_meas, R_C, [0; 0; 0], a, wrong);  % z is formed from omega_meas (A-10)
  phi_mine = my_eigenangle_deg(R_B, R_C);
  % The same component by rcac itself.
  request = struct("component", "performance", "R_B", R_B, "omega", omega_meas, "R_C", R_C, "omega_C", [0; 0; 0]);
  r = rcac_eval(rcac, request);
  % Absolute differences: z's entries are sums of terms of size a_i |R~| <= 3, so a double
  % evaluation errs by a few 1e-15 whatever |z| is (near the command z is tiny and a relative
  % difference would measure cancellation, not your code).
  dz_trace = max(abs(z_mine - z_trace)); dz_eval = max(abs(z_mine - r.z(:)));
  dphi = abs(phi_mine - col(T, "phi_eig_deg")(i));
  worst_z = max(worst_z, dz_trace); worst_eval = max(worst_eval, dz_eval); worst_phi = max(worst_phi, dphi);
  printf("k = %3d: max |z - z_trace| = %.1e, max |z - z_eval| = %.1e, eigenangle %.12g deg (trace %.12g)\n", k, ...
         dz_trace, dz_eval, phi_mine, col(T, "phi_eig_deg")(i));
end
% Bounds: 64 eps times the size of the terms (sum a_i = 6), about 8.5e-14; the eigenangle in degrees
% to 64 eps of 180 deg.
tol_z = 64 * eps * sum(a); tol_phi = 64 * eps * 180;
if worst_z > tol_z || worst_eval > tol_z || worst_phi > tol_phi
  error("crosscheck: z differs from the trace by %.1e and from rcac eval by %.1e (bound %.1e); eigenangle by %.1e deg (bound %.1e)", ...
        worst_z, worst_eval, tol_z, worst_phi, tol_phi);
end
printf("ok: z agrees with the golden trace and rcac eval to %.1e, the eigenangle to %.1e deg\n", tol_z, tol_phi);
