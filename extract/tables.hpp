#pragma once
// Convergence tables in the shape of the paper's Table 1: rows are times, columns are runs (coarse to
// fine, labelled by dr), each cell the approximate average error (%), then the observed order between
// successive runs and a cost line per run from its summary.json (docs/extract.md).
#include <string>
#include <vector>

#include "norms.hpp"
#include "run.hpp"

namespace sedsph::extract {

struct TableRun {
  std::string path;
  double dr = 0.0;            // m
  RunSummary cost;
};

struct ErrorTable {
  std::string curve;                 // e.g. "free-surface"
  bool vsExperiment = true;
  std::string reference;             // "experiment: <source>" or "reference run dr = 0.0025 m (<path>)"
  double referenceHeight = 0.0;      // m
  std::string referenceHeightNote;
  std::string timeOrigin;
  std::vector<double> times;         // s, rows
  std::vector<TableRun> runs;        // columns, coarse to fine
  std::vector<std::vector<Norms>> cells;   // [time][run]
};

std::string tableMarkdown(const ErrorTable& t);
std::string tableCsv(const ErrorTable& t);
std::string tableLatex(const ErrorTable& t);
/// Every norm of every cell, one row per (time, run), for scripts and for checking the table.
std::string normsCsv(const ErrorTable& t);
/// "dr = 0.005 m": the column label of a run.
std::string drLabel(double dr);
/// The caption: what the percentage is, against what, H_ref, and the observed order.
std::string tableCaption(const ErrorTable& t);

}  // namespace sedsph::extract
