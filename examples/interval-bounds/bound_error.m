% Bound your own implementation's error rigorously with rcac's certified enclosures, from Octave
% (or MATLAB) through one rcac process: `rcac eval --lines --precision interval`.
%
% "Your implementation" is the performance variable of System A (A.18-A.23) in doubles:
% R~ = R_C' R_B, omega~ = omega - R~' omega_C, S = sum_i a_i (R~' e_i) x e_i (docs/MODEL.md):
% the first six entries of z, where a sign error hides.
% For 100 random points it writes one request per line (JSON numbers: exactly its doubles), reads
% one enclosure [lo, hi] per output, and certifies |x - exact| <= max(|x - lo|, |x - hi|).
% WRONG_VARIANT=1 flips the sign of S and fails with a certain lower bound on the error.
%
% Run: RCAC=build/cli/rcac octave-cli --no-gui --norc bound_error.m
1;
function R = rot(axis, phi)
  k = axis / norm(axis);
  K = [0 -k(3) k(2); k(3) 0 -k(1); -k(2) k(1) 0];
  R = eye(3) + sin(phi) * K + (1 - cos(phi)) * K * K;
end

rcac = getenv('RCAC');
if isempty(rcac), rcac = 'rcac'; end
wrong = strcmp(getenv('WRONG_VARIANT'), '1');
a = [1 2 3];  % the nominal scenario's a_i (docs/SCENARIO_FORMAT.md)
rand('seed', 1);
n = 100;
req = tempname(); fid = fopen(req, 'w');
mine = cell(n, 1);
for t = 1:n
  RB = rot(rand(3, 1) - 0.5, 3 * (2 * rand - 1)); RC = rot(rand(3, 1) - 0.5, 3 * (2 * rand - 1));
  w = rand(3, 1) - 0.5; wC = rand(3, 1) - 0.5;
  Rt = RC' * RB;                    % your code: (A.18), (A.20), (A.21)
  wt = w - Rt' * wC;
  S = zeros(3, 1); E = eye(3);
  for i = 1:3, S = S + a(i) * cross(Rt' * E(:, i), E(:, i)); end
  if wrong, S = -S; end
  mine{t} = [wt; S];
  fprintf(fid, '%s\n', jsonencode(struct('component', 'performance', 'R_B', RB, 'omega', w, ...
                                         'R_C', RC, 'omega_C', wC)));
end
fclose(fid);
[status, out] = system(sprintf('"%s" eval --lines --precision interval < "%s"', rcac, req));
delete(req);
if status ~= 0, error('bound_error: rcac eval --lines failed (%d): %s', status, out); end
lines = strsplit(strtrim(out), "\n");
worst = 0;
for t = 1:n
  r = jsondecode(lines{t});
  enc = [r.omega_tilde; r.S];     % 6 cells, each {lo; hi} as decimal strings
  x = mine{t};
  for j = 1:6
    % str2double rounds each endpoint to the nearest double: widen by one eps to stay outside.
    lo = str2double(enc{j}{1}); lo = lo - eps(lo);
    hi = str2double(enc{j}{2}); hi = hi + eps(hi);
    at_most = max(abs(x(j) - lo), abs(x(j) - hi));   % certified |x - exact| <= at_most
    at_least = max([lo - x(j), x(j) - hi, 0]);        % certified |x - exact| >= at_least
    if at_most > 1e-14   % the inputs and outputs are of order 1: a few ulp
      error('bound_error: point %d, output %d = %.17g: its error is at least %.3g (the exact value is in [%.17g, %.17g])', ...
            t, j, x(j), at_least, lo, hi);
    end
    worst = max(worst, at_most);
  end
end
printf('ok: %d performance evaluations, every |error| certified at most %.3g\n', n, worst);
