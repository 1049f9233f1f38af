#!/bin/sh
# MAT files load in GNU Octave with load(): a run of the F-16 written as
# CSV, as MAT 5 (-o run.mat) and as MAT 7.3 (--mat73), and the Beaver's
# linear model written as MAT (lin -o lin.mat) and as an Octave script
# (lin -o lin.m). Octave reads each MAT file, and every variable, column
# name and value must match the CSV (or the script); the F-16's units must
# be its English ones. Skipped (exit 77) when octave-cli is not installed.
# Usage: test_mat_octave.sh FDCRUN SOURCE_DIR
set -eu
# Octave warns that it cannot read MAT 7.3 cells (see check.m): not a failure.
fdcrun=$1
src=$2
if ! command -v octave-cli >/dev/null 2>&1; then
  echo "octave-cli not installed (Debian package octave): test skipped"
  exit 77
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$src"
"$fdcrun" diagrams/f16.xml --stop 2 -o "$dir/run.csv"
"$fdcrun" diagrams/f16.xml --stop 2 -o "$dir/run.mat"
"$fdcrun" diagrams/f16.xml --stop 2 --mat73 -o "$dir/run73.mat"
"$fdcrun" lin diagrams/beaver.xml -o "$dir/lin.mat" >/dev/null
"$fdcrun" lin diagrams/beaver.xml -o "$dir/lin.m" >/dev/null
cd "$dir"
cat > check.m <<'OCTAVE'
1;
function check_run(file, names_file)
  % The CSV: its header names the columns, the rows are the values
  % (written with 15 significant digits, so compared to 1e-14 relative).
  fid = fopen('run.csv'); header = strsplit(fgetl(fid), ','); fclose(fid);
  csv = dlmread('run.csv', ',', 1, 0);
  s = load(file);
  meta = load(names_file);  % the names and units (see below for MAT 7.3)
  assert(numel(s.time) == rows(csv) && max(abs(s.time(:) - csv(:, 1))) <= 1e-14 * max(abs(csv(:, 1))), ...
         [file ': time differs from the CSV']);
  vars = fieldnames(s); ncols = 1;
  for i = 1:numel(vars)
    v = vars{i};
    % Skips time, the name and unit lists, and what Octave makes of MAT 7.3's #refs#.
    if strcmp(v, 'time') || ~isfield(meta, [v '_names']), continue; end
    names = meta.([v '_names']);
    assert(size(s.(v), 2) == numel(names), [file ': ' v ' and its names differ in width']);
    for k = 1:numel(names)
      c = find(strcmp(header, names{k}));
      assert(numel(c) == 1, [file ': column ' names{k} ' is not in the CSV']);
      d = s.(v)(:, k) - csv(:, c);
      assert(max(abs(d)) <= 1e-14 * max(1, max(abs(csv(:, c)))), ...
             [file ': ' names{k} ' differs from the CSV']);
      ncols = ncols + 1;
    end
  end
  assert(ncols == numel(header), [file ': not every CSV column is in the MAT file']);
  % The F-16's units (lib/f16.xml): ft/s and ft, angles in rad.
  u = meta.f16_x_units; n = meta.f16_x_names;
  assert(strcmp(n{1}, 'f16.x.V') && strcmp(u{1}, 'ft/s'), [file ': V is not in ft/s']);
  assert(strcmp(n{12}, 'f16.x.H') && strcmp(u{12}, 'ft'), [file ': H is not in ft']);
  assert(strcmp(u{2}, 'rad'), [file ': alpha is not in rad']);
  assert(strcmp(meta.u_y_units{1}, '-') && strcmp(meta.u_y_units{2}, 'deg'), ...
         [file ': the inputs units are wrong']);
  printf('%s: %d columns and their units match the CSV\n', file, ncols);
end

check_run('run.mat', 'run.mat');
% Octave 7.3 reads a MAT 7.3 file's matrices but not its cell arrays (HDF5
% object references, which MATLAB and h5py read): the names and units are
% taken from the MAT 5 file, the values from the MAT 7.3 one.
check_run('run73.mat', 'run.mat');

% The linear model: the MAT file against the Octave script of the same model.
m = load('lin.mat');
lin;   % runs lin.m: A B C D x0 u0 y0 f0 and the name lists
for v = {'A', 'B', 'C', 'D', 'x0', 'u0', 'y0', 'f0'}
  a = m.(v{1}); b = eval(v{1});
  assert(isequal(size(a), size(b)), ['lin.mat: ' v{1} ' has another size']);
  assert(max(abs(a(:) - b(:))) <= 1e-14 * max(1, max(abs(b(:)))), ['lin.mat: ' v{1} ' differs']);
end
assert(isequal(m.state_names(:), state_names(:)), 'lin.mat: state names differ');
assert(isequal(m.input_names(:), input_names(:)), 'lin.mat: input names differ');
assert(isequal(m.output_names(:), output_names(:)), 'lin.mat: output names differ');
% The modes are the eigenvalues of A.
lam = eig(A);
assert(size(m.modes, 1) == numel(m.mode_names), 'lin.mat: a mode without a name');
for k = 1:size(m.modes, 1)
  z = m.modes(k, 1) + 1i * m.modes(k, 2);
  assert(min(abs(lam - z)) <= 1e-9 * max(1, abs(z)), 'lin.mat: a mode is not an eigenvalue of A');
end
printf('lin.mat: A %dx%d, B, C, D, names and %d modes match lin.m\n', rows(A), columns(A), size(m.modes, 1));
OCTAVE
status=0
octave-cli --no-gui --no-window-system -q check.m >out.txt 2>&1 || status=$?
grep -v -e "^warning: load: can't read" -e '^warning: called from' -e '^    ' -e '^$' \
  -e 'ignoring const execution_exception' out.txt || true
exit $status
