// Cited correctly: docs/mechanics.md section 1.1, docs/mechanics.md rule 1, docs/mechanics.md E1,
// docs/mechanics.md#1-frames and docs/mechanics.md, "Frames".
// Integration: docs/mechanics.md section 7.3 (no such section here).
// The command line: docs/cli.md (no such file here).
// Style: ../../../docs/contributing.md (outside this tree).
// Figures: docs/figures (no such folder here).
// Validity: docs/mechanics.md rule 2 (no such rule here); examples: docs/mechanics.md E2 (no such row here).
// Parameters: docs/mechanics.md#parameters (no such anchor here); docs/mechanics.md, "Limits" (no such heading here).
