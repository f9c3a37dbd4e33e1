# Google Benchmark programs; figures are recorded in docs/PERFORMANCE.md.
