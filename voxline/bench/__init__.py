"""voxline.bench: the timing comparison behind ``voxline bench`` (the paper's Table 2).

- :mod:`~voxline.bench.workloads`: the paper's pyramid and seeded random lines;
- :mod:`~voxline.bench.timing`: interleaved rounds, medians, progress on stderr;
- :mod:`~voxline.bench.native`: the four C kernels over a whole workload, checksums;
- :mod:`~voxline.bench.python_table`: per-line cost of the Python paths and peers;
- :mod:`~voxline.bench.closed_form`: the exact NumPy peer written for the benchmark;
- :mod:`~voxline.bench.table2`: the paper's printed Table 2;
- :mod:`~voxline.bench.suite`: one run; :mod:`~voxline.bench.targets`: the issue's targets;
- :mod:`~voxline.bench.report`, :mod:`~voxline.bench.record`, :mod:`~voxline.bench.schema`,
  :mod:`~voxline.bench.plot`: the text tables, the JSON record and its schema, the figure;
- :mod:`~voxline.bench.machine`: CPU, cores, compiler flags, versions.

Timings are measured and recorded here, never asserted in a test.
"""
