// Cited correctly: docs/guide.md section 1.1, docs/guide.md rule 1, docs/guide.md E1,
// docs/guide.md#1-frames and docs/guide.md, "Frames".
// Integration: docs/guide.md section 7.3 (no such section).
// The command line: docs/cli.md (no such file).
// Style: ../shared/docs/style.md (outside the repository).
// Plan format: spec/plan-format.md (not in the repository).
// Validity: docs/guide.md rule 2 (no such rule); examples: docs/guide.md E2 (no such row).
// Parameters: docs/guide.md#parameters (no such anchor); docs/guide.md, "Limits" (no such heading).
