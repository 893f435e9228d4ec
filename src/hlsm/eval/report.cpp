#include "hlsm/eval/report.h"

#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hlsm/alfred/metrics.h"
#include "hlsm/alfred/task_type.h"
#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"

namespace hlsm {

namespace {

// Everything both pages show, computed once so the two always agree.
struct ReportData {
  Metrics metrics;
  std::vector<std::pair<std::string, int>> failures;  // failure_counts, in enum order
  int failed_episodes = 0;
  long long steps = 0;
  long long failed_actions = 0;
  double agent_seconds = 0.0;
  std::map<EpisodeEnd, int> ends;
};

ReportData gather(const EvalRun& run) {
  ReportData data;
  std::vector<EpisodeRecord> records;
  records.reserve(run.episodes.size());
  for (const EpisodeResult& episode : run.episodes) {
    records.push_back(episode.record);
    data.steps += episode.record.steps;
    data.failed_actions += episode.failed_actions;
    data.agent_seconds += episode.agent_seconds;
    data.failed_episodes += episode.record.success ? 0 : 1;
    ++data.ends[episode.end];
  }
  data.metrics = compute_metrics(run.split, records);
  // Enum order (none first, then roughly the order an episode can go wrong), not alphabetical.
  const std::map<std::string, int> counts = failure_counts(run);
  for (int c = 0; c < kNumFailureCategories; ++c) {
    const std::string name(failure_category_name(static_cast<FailureCategory>(c)));
    data.failures.emplace_back(name, counts.at(name));
  }
  return data;
}

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

// Rates are shown as percentages, as in the ALFRED leaderboard and the HLSM paper.
std::string percent(double rate) {
  return fixed(100.0 * rate, 2);
}

double agent_ms_per_step(const ReportData& d) {
  return d.steps > 0 ? d.agent_seconds / static_cast<double>(d.steps) * 1000.0 : 0.0;
}

// Share of failed episodes; a dash when nothing failed (0/0).
std::string share(int count, int failed) {
  return failed > 0 ? percent(static_cast<double>(count) / failed) + "%" : "-";
}

std::string title(const EvalRun& run) {
  return "HLSM evaluation: " + run.split + " (perception " + run.perception + ", subgoals " +
         run.subgoals + ", seed " + std::to_string(run.seed) + ")";
}

std::string run_line(const EvalRun& run) {
  return "Shard " + run.shard + ", " +
         (run.per_trajectory ? "one annotation per trajectory" : "every annotation") + ", " +
         fixed(run.wall_seconds, 1) + " s wall time.";
}

// Percent-encodes a relative path for use as a URL, keeping the separators.
std::string url_path(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const unsigned char c : path) {
    const bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_' || c == '.' || c == '~' || c == '/';
    if (keep) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 0xF];
    }
  }
  return out;
}

// ---- Markdown ------------------------------------------------------------------------------

// Free text on one line: Markdown punctuation is backslash-escaped so an instruction or a
// detail cannot split a table cell or become a link, HTML or emphasis. Underscores are left
// alone so identifiers stay readable in the raw file (GitHub Markdown ignores intraword ones).
std::string md(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '\n':
      case '\r':
        out += ' ';
        break;
      case '\\':
      case '`':
      case '*':
      case '[':
      case ']':
      case '<':
      case '>':
      case '|':
        out += '\\';
        out += c;
        break;
      default:
        out += c;
    }
  }
  return out;
}

void md_row(std::ostringstream& out, const std::vector<std::string>& cells) {
  out << "|";
  for (const std::string& cell : cells) {
    out << " " << cell << " |";
  }
  out << "\n";
}

void md_header(std::ostringstream& out, const std::vector<std::string>& cells) {
  md_row(out, cells);
  out << "|";
  for (std::size_t i = 0; i < cells.size(); ++i) {
    out << (i == 0 ? "---|" : "---:|");
  }
  out << "\n";
}

std::vector<std::string> summary_cells(const std::string& label, const MetricSummary& s) {
  return {label,
          std::to_string(s.episodes),
          std::to_string(s.successes),
          percent(s.sr),
          percent(s.gc),
          percent(s.plw_sr),
          percent(s.plw_gc)};
}

std::vector<std::string> summary_columns() {
  return {"", "Episodes", "Successes", "SR (%)", "GC (%)", "PLW SR (%)", "PLW GC (%)"};
}

std::string outcome(const EpisodeResult& e) {
  return std::string(e.record.success ? "success" : "failure") + ", goal conditions " +
         std::to_string(e.record.goal_conditions_met) + "/" +
         std::to_string(e.record.goal_conditions_total) + ", " + std::to_string(e.record.steps) +
         " steps (expert " + std::to_string(e.record.expert_length) + "), " +
         std::to_string(e.failed_actions) + " failed actions, ended by " +
         std::string(episode_end_name(e.end)) + ", subgoals " + std::to_string(e.subgoals_done) +
         " done / " + std::to_string(e.subgoals_failed) + " failed";
}

std::string episode_heading(std::size_t index, const EpisodeResult& e) {
  return "Episode " + std::to_string(index) + ": " +
         std::string(task_type_name(e.record.task_type));
}

std::string trajectory_key(const EpisodeResult& e) {
  return e.record.trajectory + " (repeat_idx " + std::to_string(e.record.repeat_idx) + ")";
}

std::string markdown(const EvalRun& run, const ReportData& d,
                     const std::vector<EpisodePictures>& pictures) {
  std::ostringstream out;
  out << "# " << md(title(run)) << "\n\n" << md(run_line(run)) << "\n\n";

  out << "## Results\n\n";
  md_header(out, summary_columns());
  md_row(out, summary_cells("**All**", d.metrics.overall));
  for (const TaskType type : all_task_types()) {
    const auto it = d.metrics.by_task_type.find(std::string(task_type_name(type)));
    if (it != d.metrics.by_task_type.end()) {
      md_row(out, summary_cells(md(it->first), it->second));
    }
  }

  out << "\n## Failure categories\n\n"
      << d.failed_episodes << " of " << run.episodes.size() << " episodes failed.\n\n";
  md_header(out, {"Category", "Episodes", "Share of failed"});
  for (const auto& [name, count] : d.failures) {
    md_row(out, {md(name), std::to_string(count), share(count, d.failed_episodes)});
  }

  out << "\n## Steps\n\n";
  md_header(out, {"Quantity", "Value"});
  md_row(out, {"Steps", std::to_string(d.steps)});
  md_row(out, {"Failed actions", std::to_string(d.failed_actions)});
  md_row(out, {"Agent ms per step", fixed(agent_ms_per_step(d), 2)});
  for (const EpisodeEnd end :
       {EpisodeEnd::kStop, EpisodeEnd::kHorizon, EpisodeEnd::kFailureLimit}) {
    const auto it = d.ends.find(end);
    md_row(out, {"Ended by " + md(std::string(episode_end_name(end))),
                 std::to_string(it == d.ends.end() ? 0 : it->second)});
  }

  if (!pictures.empty()) {
    out << "\n## Sampled episodes\n";
  }
  for (const EpisodePictures& p : pictures) {
    const EpisodeResult& e = run.episodes[p.episode];
    out << "\n### " << md(episode_heading(p.episode, e)) << "\n\n";
    out << "- Instruction: " << md(e.instruction) << "\n";
    out << "- Trajectory: " << md(trajectory_key(e)) << ", floor plan " << md(e.floor_plan) << "\n";
    out << "- Outcome: " << md(outcome(e)) << "\n";
    out << "- Category: " << md(std::string(failure_category_name(e.category))) << "\n";
    out << "- Detail: " << (e.failure_detail.empty() ? "-" : md(e.failure_detail)) << "\n";
    for (std::size_t i = 0; i < p.images.size(); ++i) {
      out << "\n![" << md(p.captions[i]) << "](" << url_path(p.images[i]) << ")\n\n*"
          << md(p.captions[i]) << "*\n";
    }
  }
  return out.str();
}

// ---- HTML ----------------------------------------------------------------------------------

std::string html(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Cells are already-escaped HTML; the first column is a row header.
void html_row(std::ostringstream& out, const std::vector<std::string>& cells,
              const char* tag = "td") {
  out << "<tr>";
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const char* t = i == 0 && std::string(tag) == "td" ? "th" : tag;
    out << "<" << t << ">" << cells[i] << "</" << t << ">";
  }
  out << "</tr>\n";
}

constexpr const char* kStyle =
    R"(body{font-family:sans-serif;margin:2em auto;max-width:70em;color:#222}
table{border-collapse:collapse;margin:1em 0}
th,td{border:1px solid #ccc;padding:.3em .6em;text-align:right}
tr>th:first-child{text-align:left}
thead th{background:#eee}
section.episode{border-top:1px solid #ccc;margin-top:2em}
dl{display:grid;grid-template-columns:max-content auto;gap:.2em 1em}
dt{font-weight:bold}
dd{margin:0}
figure{display:inline-block;margin:.5em;vertical-align:top}
figure img{max-width:32em;border:1px solid #ccc}
figcaption{font-size:.9em;color:#555}
.success{color:#080}
.failure{color:#b00}
)";

std::string html_page(const EvalRun& run, const ReportData& d,
                      const std::vector<EpisodePictures>& pictures) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
      << html(title(run)) << "</title>\n<style>\n"
      << kStyle << "</style>\n</head>\n<body>\n<h1>" << html(title(run)) << "</h1>\n<p>"
      << html(run_line(run)) << "</p>\n";

  out << "<h2>Results</h2>\n<table>\n<thead>\n";
  html_row(out, summary_columns(), "th");
  out << "</thead>\n<tbody>\n";
  html_row(out, summary_cells("All", d.metrics.overall));
  for (const TaskType type : all_task_types()) {
    const auto it = d.metrics.by_task_type.find(std::string(task_type_name(type)));
    if (it != d.metrics.by_task_type.end()) {
      html_row(out, summary_cells(html(it->first), it->second));
    }
  }
  out << "</tbody>\n</table>\n";

  out << "<h2>Failure categories</h2>\n<p>" << d.failed_episodes << " of " << run.episodes.size()
      << " episodes failed.</p>\n<table>\n<thead>\n";
  html_row(out, {"Category", "Episodes", "Share of failed"}, "th");
  out << "</thead>\n<tbody>\n";
  for (const auto& [name, count] : d.failures) {
    html_row(out, {html(name), std::to_string(count), share(count, d.failed_episodes)});
  }
  out << "</tbody>\n</table>\n";

  out << "<h2>Steps</h2>\n<table>\n<tbody>\n";
  html_row(out, {"Steps", std::to_string(d.steps)});
  html_row(out, {"Failed actions", std::to_string(d.failed_actions)});
  html_row(out, {"Agent ms per step", fixed(agent_ms_per_step(d), 2)});
  for (const EpisodeEnd end :
       {EpisodeEnd::kStop, EpisodeEnd::kHorizon, EpisodeEnd::kFailureLimit}) {
    const auto it = d.ends.find(end);
    html_row(out, {"Ended by " + html(std::string(episode_end_name(end))),
                   std::to_string(it == d.ends.end() ? 0 : it->second)});
  }
  out << "</tbody>\n</table>\n";

  if (!pictures.empty()) {
    out << "<h2>Sampled episodes</h2>\n";
  }
  for (const EpisodePictures& p : pictures) {
    const EpisodeResult& e = run.episodes[p.episode];
    const char* cls = e.record.success ? "success" : "failure";
    out << "<section class=\"episode\">\n<h3>" << html(episode_heading(p.episode, e))
        << "</h3>\n<dl>\n"
        << "<dt>Instruction</dt><dd>" << html(e.instruction) << "</dd>\n"
        << "<dt>Trajectory</dt><dd><code>" << html(trajectory_key(e)) << "</code>, floor plan "
        << html(e.floor_plan) << "</dd>\n"
        << "<dt>Outcome</dt><dd class=\"" << cls << "\">" << html(outcome(e)) << "</dd>\n"
        << "<dt>Category</dt><dd>" << html(std::string(failure_category_name(e.category)))
        << "</dd>\n"
        << "<dt>Detail</dt><dd>" << (e.failure_detail.empty() ? "-" : html(e.failure_detail))
        << "</dd>\n</dl>\n";
    for (std::size_t i = 0; i < p.images.size(); ++i) {
      out << "<figure><img src=\"" << html(url_path(p.images[i])) << "\" alt=\""
          << html(p.captions[i]) << "\"><figcaption>" << html(p.captions[i])
          << "</figcaption></figure>\n";
    }
    out << "</section>\n";
  }
  out << "</body>\n</html>\n";
  return out.str();
}

// The pictures are written by the runner; a bad index or path is a caller bug, caught before
// anything is written.
void check_pictures(const EvalRun& run, const std::vector<EpisodePictures>& pictures) {
  for (const EpisodePictures& p : pictures) {
    const std::string which = "report: sampled episode " + std::to_string(p.episode);
    if (p.episode >= run.episodes.size()) {
      throw Error(which + " is out of range (the run has " + std::to_string(run.episodes.size()) +
                  " episodes)");
    }
    if (p.captions.size() != p.images.size()) {
      throw Error(which + " has " + std::to_string(p.images.size()) + " images but " +
                  std::to_string(p.captions.size()) + " captions");
    }
    for (const std::string& image : p.images) {
      const std::filesystem::path path(image);
      if (image.empty() || path.is_absolute() || path.has_root_name()) {
        std::string message = which;
        message += ": image path '" + image + "' must be relative to the report directory";
        throw Error(message);
      }
    }
  }
}

}  // namespace

void write_report(const std::filesystem::path& dir, const EvalRun& run,
                  const std::vector<EpisodePictures>& pictures) {
  check_pictures(run, pictures);
  const ReportData data = gather(run);
  write_file_atomically(dir / "report.md", markdown(run, data, pictures));
  write_file_atomically(dir / "index.html", html_page(run, data, pictures));
}

}  // namespace hlsm
