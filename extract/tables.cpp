// Table writers: Markdown, CSV, LaTeX and the long norms CSV; layout in docs/extract.md.
#include "tables.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "text.hpp"

namespace sedsph::extract {
namespace {

/// Decimals of the percentages and orders: as in the paper's Table 1. Count.
constexpr int kTableDecimals = 2;

/// The successive pairs of runs (k, k + 1) of different dr: the observed order is defined between them
/// only (a study of scene choices compares runs of one dr).
std::vector<std::size_t> orderPairs(const ErrorTable& t) {
  std::vector<std::size_t> ks;
  for (std::size_t k = 0; k + 1 < t.runs.size(); ++k)
    if (t.runs[k].dr != t.runs[k + 1].dr) ks.push_back(k);
  return ks;
}

/// A run's column: its dr, and its directory's name where another run of the table has the same dr.
std::string runLabel(const ErrorTable& t, std::size_t k) {
  const double dr = t.runs[k].dr;
  const auto same = std::count_if(t.runs.begin(), t.runs.end(), [&](const TableRun& r) { return r.dr == dr; });
  if (same < 2) return drLabel(dr);
  return drLabel(dr) + " (" + std::filesystem::path(t.runs[k].path).lexically_normal().filename().string() + ")";
}

std::string orderLabel(const ErrorTable& t, std::size_t k) {
  return "p (" + formatNumber(t.runs[k].dr) + " / " + formatNumber(t.runs[k + 1].dr) + ")";
}
double order(const ErrorTable& t, std::size_t row, std::size_t k) {
  return observedOrder(t.cells[row][k].percent, t.cells[row][k + 1].percent, t.runs[k].dr, t.runs[k + 1].dr);
}
std::string cell(double v) { return std::isnan(v) ? "-" : formatFixed(v, kTableDecimals); }

/// The cost lines: label, then one value per run; the MPI ranks only when a run had more than one (its
/// threads are those of each rank).
std::vector<std::pair<std::string, std::vector<std::string>>> costRows(const ErrorTable& t) {
  std::vector<std::pair<std::string, std::vector<std::string>>> rows = {
      {"cost: particles", {}}, {"cost: steps", {}}, {"cost: wall s", {}}, {"cost: threads", {}}, {"cost: ranks", {}}};
  bool ranks = false;
  for (const auto& r : t.runs) {
    rows[0].second.push_back(std::to_string(r.cost.particles));
    rows[1].second.push_back(std::to_string(r.cost.steps));
    rows[2].second.push_back(formatNumber(r.cost.wallSeconds, 4));
    rows[3].second.push_back(std::to_string(r.cost.threads));
    rows[4].second.push_back(std::to_string(r.cost.ranks));
    ranks = ranks || r.cost.ranks > 1;
  }
  if (!ranks) rows.pop_back();
  return rows;
}

/// One row of a delimited table: cells joined by `sep`, between `open` and `close`.
std::string row(const std::vector<std::string>& cells, const std::string& open, const std::string& sep,
                const std::string& close) {
  return open + joinNames(cells, sep) + close + "\n";
}

std::vector<std::string> header(const ErrorTable& t, const std::string& first) {
  std::vector<std::string> h = {first};
  for (std::size_t k = 0; k < t.runs.size(); ++k) h.push_back(runLabel(t, k));
  for (std::size_t k : orderPairs(t)) h.push_back(orderLabel(t, k));
  return h;
}

std::vector<std::string> errorRow(const ErrorTable& t, std::size_t i) {
  std::vector<std::string> cells = {formatNumber(t.times[i])};
  for (const auto& n : t.cells[i]) cells.push_back(cell(n.percent));
  for (std::size_t k : orderPairs(t)) cells.push_back(cell(order(t, i, k)));
  return cells;
}

std::vector<std::string> costRow(const ErrorTable& t, const std::string& label, const std::vector<std::string>& values) {
  std::vector<std::string> cells = {label};
  cells.insert(cells.end(), values.begin(), values.end());
  cells.resize(1 + t.runs.size() + orderPairs(t).size(), "");
  return cells;
}

}  // namespace

std::string drLabel(double dr) { return "dr = " + formatNumber(dr) + " m"; }

std::string tableCaption(const ErrorTable& t) {
  return "Approximate average error (%) of the computed " + t.curve + " envelope vs " + t.reference +
         ": 100 x L1 / H_ref, L1 = mean |z_computed - z_reference| over the x range both cover, H_ref = " +
         formatNumber(t.referenceHeight) + " m" + (t.referenceHeightNote.empty() ? "" : " (" + t.referenceHeightNote + ")") +
         "; times in s from time origin " + t.timeOrigin + "; p = log(e_coarse / e_fine) / log(dr_coarse / dr_fine).";
}

std::string tableMarkdown(const ErrorTable& t) {
  std::ostringstream out;
  const auto h = header(t, "time (s)");
  out << "Table: " << tableCaption(t) << "\n\n" << row(h, "| ", " | ", " |");
  out << row(std::vector<std::string>(h.size(), "---:"), "|", "|", "|");
  for (std::size_t i = 0; i < t.times.size(); ++i) out << row(errorRow(t, i), "| ", " | ", " |");
  for (const auto& [label, values] : costRows(t)) out << row(costRow(t, label, values), "| ", " | ", " |");
  return out.str();
}

std::string tableCsv(const ErrorTable& t) {
  std::ostringstream out;
  out << "# " << tableCaption(t) << "\n" << row(header(t, "time_s"), "", ",", "");
  for (std::size_t i = 0; i < t.times.size(); ++i) out << row(errorRow(t, i), "", ",", "");
  for (const auto& [label, values] : costRows(t)) out << row(costRow(t, label, values), "", ",", "");
  return out.str();
}

std::string tableLatex(const ErrorTable& t) {
  std::ostringstream out;
  const std::size_t orders = orderPairs(t).size();
  out << "\\begin{table}\n\\caption{" << tableCaption(t) << "}\n\\begin{tabular}{l" << std::string(t.runs.size(), 'c')
      << std::string(orders, 'c') << "}\n\\hline\ntime (s) & \\multicolumn{" << t.runs.size()
      << "}{c}{approximate average error (\\%)}";
  if (orders > 0) out << " & \\multicolumn{" << orders << "}{c}{observed order $p$}";
  out << " \\\\\n";
  auto h = header(t, "");
  for (std::size_t k = 1; k < h.size(); ++k) h[k] = "$" + h[k] + "$";
  out << row(h, "", " & ", " \\\\") << "\\hline\n";
  for (std::size_t i = 0; i < t.times.size(); ++i) out << row(errorRow(t, i), "", " & ", " \\\\");
  out << "\\hline\n";
  for (const auto& [label, values] : costRows(t)) out << row(costRow(t, label, values), "", " & ", " \\\\");
  out << "\\hline\n\\end{tabular}\n\\end{table}\n";
  return out.str();
}

std::string normsCsv(const ErrorTable& t) {
  std::ostringstream out;
  out << "# " << tableCaption(t) << "\n"
      << "time_s,run,dr_m,reference,points,x0_m,x1_m,L1_m,L2_m,Linf_m,L1_dr,L2_dr,Linf_dr,error_pct,"
         "reference_envelope\n";
  for (std::size_t i = 0; i < t.times.size(); ++i)
    for (std::size_t k = 0; k < t.runs.size(); ++k) {
      const Norms& n = t.cells[i][k];
      out << row({formatNumber(t.times[i]), t.runs[k].path, formatNumber(t.runs[k].dr),
                  t.vsExperiment ? "experiment" : "reference run", std::to_string(n.points), formatNumber(n.x0),
                  formatNumber(n.x1), formatNumber(n.l1), formatNumber(n.l2), formatNumber(n.linf),
                  formatNumber(n.l1 / n.dr), formatNumber(n.l2 / n.dr), formatNumber(n.linf / n.dr),
                  formatNumber(n.percent), n.referenceOverturns ? "overturns: envelope used" : "single-valued"},
                 "", ",", "");
    }
  return out.str();
}

}  // namespace sedsph::extract
