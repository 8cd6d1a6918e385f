// Poses: docs/guide.md section 1.1 (exists).
// Integration: docs/guide.md section 7.3 (no such section).
// The command line: docs/cli.md (no such file).
// Style: ../shared/docs/style.md (outside the repository).
// Plan format: spec/plan-format.md (not in the repository).
