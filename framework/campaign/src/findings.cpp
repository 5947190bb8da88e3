#include "columba/campaign/findings.hpp"

#include <algorithm>
#include <functional>
#include <optional>

#include "columba/error.hpp"

namespace columba::campaign {

namespace {

using Rows = std::vector<const TableRow*>;
using Value = std::function<std::optional<double>(const TableRow&)>;

constexpr int kDigits = 4;  // significant digits of a number in a sentence

std::string number(double value) { return format_number(value, kDigits); }

std::string percent(double share) { return format_number(100 * share, 3) + "%"; }

// "A", "A and B", "A, B and C".
std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (std::size_t i = 0; i < words.size(); ++i)
    text += (i == 0 ? "" : i + 1 == words.size() ? " and " : ", ") + words[i];
  return text;
}

// The pipelines whose value is the smallest (several on a tie), and that value; nothing when no
// row has the value.
std::optional<std::pair<std::vector<std::string>, double>> lowest(const Rows& rows,
                                                                  const Value& value) {
  std::optional<double> best;
  for (const TableRow* row : rows)
    if (const auto v = value(*row); v && (!best || *v < *best)) best = v;
  if (!best) return std::nullopt;
  std::vector<std::string> names;
  for (const TableRow* row : rows)
    if (const auto v = value(*row); v && *v == *best) names.push_back(row->pipeline);
  return std::pair(names, *best);
}

// "PSO has the lowest mean cost (0.01)", "PSO and PIO tie for the lowest mean cost (0)".
std::string lowest_phrase(const std::pair<std::vector<std::string>, double>& found,
                          const std::string& what) {
  const bool tie = found.first.size() > 1;
  return joined(found.first) + (tie ? " tie for " : " has ") + "the lowest " + what + " (" +
         number(found.second) + ")";
}

std::string lowest_cost_sentence(const Rows& rows) {
  const auto mean = lowest(rows, [](const TableRow& r) { return r.cost.mean; });
  const auto median = lowest(rows, [](const TableRow& r) { return r.cost.median; });
  if (mean->first.size() == 1 && mean->first == median->first)
    return mean->first.front() + " has the lowest mean cost (" + number(mean->second) +
           ") and the lowest median cost (" + number(median->second) + ").";
  return lowest_phrase(*mean, "mean cost") + "; " + lowest_phrase(*median, "median cost") + ".";
}

std::string p_text(double p) { return "Holm-corrected p = " + format_number(p, 3); }

std::vector<std::string> comparison_sentences(const Rows& rows, const std::string& reference,
                                              double significance) {
  const bool reference_ran = std::any_of(
      rows.begin(), rows.end(), [&](const TableRow* r) { return r->pipeline == reference; });
  if (!reference_ran) return {reference + ", the reference, has no runs here: nothing is tested."};
  if (rows.size() == 1) return {"Only the reference, " + reference + ", ran here."};
  std::vector<std::string> sentences, alike;
  for (const TableRow* row : rows) {
    if (!row->test || !row->p_holm) continue;
    if (*row->p_holm < significance) {
      sentences.push_back(row->pipeline + "'s costs are " +
                          (row->test->z < 0 ? "lower" : "higher") + " than " + reference + "'s (" +
                          p_text(*row->p_holm) + ").");
    } else {
      alike.push_back(row->pipeline + " " + format_number(*row->p_holm, 3));
    }
  }
  const std::string level = format_number(100 * significance, 3) + "%";
  if (!alike.empty())
    sentences.push_back("No difference from " + reference + " is significant at the " + level +
                        " level (Holm-corrected p): " + joined(alike) + ".");
  return sentences;
}

std::optional<std::string> feasibility_sentence(const Rows& rows) {
  std::vector<std::string> rates;
  bool all = true, none = true;
  for (const TableRow* row : rows) {
    if (!row->feasible_share) continue;
    rates.push_back(row->pipeline + " " + percent(*row->feasible_share));
    all = all && *row->feasible_share == 1.0;
    none = none && *row->feasible_share == 0.0;
  }
  if (rates.empty()) return std::nullopt;
  if (rates.size() == rows.size() && all) return "Every run of every pipeline is feasible.";
  if (rates.size() == rows.size() && none) return "No run of any pipeline is feasible.";
  return "Feasible runs: " + joined(rates) + ".";
}

std::optional<std::string> best_known_sentence(const Rows& rows) {
  const auto closest = lowest(rows, [](const TableRow& r) { return r.ratio_to_best; });
  if (!closest) return std::nullopt;
  return "Closest to the best known cost: " + joined(closest->first) + " (mean J/J_best " +
         number(closest->second) + ").";
}

std::string fastest_sentence(const Rows& rows) {
  const auto fastest = lowest(rows, [](const TableRow& r) { return 1e3 * r.seconds.mean; });
  return "Fastest: " + joined(fastest->first) + " (" + number(fastest->second) + " ms a run).";
}

}  // namespace

std::vector<std::string> findings(const CampaignTable& table, const std::string& problem,
                                  double significance) {
  Rows rows;
  for (const auto& row : table.rows)
    if (row.problem == problem) rows.push_back(&row);
  if (rows.empty()) throw usage_error("no results for problem '" + problem + "'");
  std::vector<std::string> sentences{lowest_cost_sentence(rows)};
  for (auto& sentence : comparison_sentences(rows, table.reference, significance))
    sentences.push_back(std::move(sentence));
  if (auto sentence = feasibility_sentence(rows)) sentences.push_back(std::move(*sentence));
  if (auto sentence = best_known_sentence(rows)) sentences.push_back(std::move(*sentence));
  sentences.push_back(fastest_sentence(rows));
  return sentences;
}

}  // namespace columba::campaign
