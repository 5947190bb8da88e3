#include "columba/campaign/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "columba/campaign/text_table.hpp"

namespace columba::campaign {

namespace {

constexpr int kBarWidth = 24;
constexpr auto kRedrawInterval = std::chrono::milliseconds(200);

}  // namespace

std::string format_duration(double seconds) {
  const auto total = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  char text[32];
  if (total >= 3600)
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", total / 3600, total / 60 % 60,
                  total % 60);
  else
    std::snprintf(text, sizeof text, "%lld:%02lld", total / 60, total % 60);
  return text;
}

CampaignProgress::CampaignProgress(std::ostream& out, bool terminal, std::size_t total,
                                   std::size_t done)
    : out_(out), terminal_(terminal), total_(total), done_(done) {}

std::string CampaignProgress::timing() const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string text = "elapsed " + format_duration(elapsed);
  if (done_here_ > 0)
    text += ", ETA " + format_duration(elapsed / static_cast<double>(done_here_) *
                                       static_cast<double>(total_ - done_));
  return text;
}

void CampaignProgress::draw_bar() {
  const int filled = total_ == 0 ? kBarWidth : static_cast<int>(kBarWidth * done_ / total_);
  out_ << "\r\033[K[" << std::string(filled, '#') << std::string(kBarWidth - filled, '-') << "] "
       << done_ << '/' << total_;
  if (!running_.empty()) {
    out_ << "  " << running_.front().first << " (iteration " << running_.front().second << ')';
    if (running_.size() > 1) out_ << " +" << running_.size() - 1 << " going";
  }
  out_ << "  " << timing() << std::flush;
  last_draw_ = std::chrono::steady_clock::now();
}

void CampaignProgress::started(const std::string& identity) {
  const std::lock_guard lock(mutex_);
  running_.emplace_back(identity, 0);
  if (terminal_) draw_bar();
}

void CampaignProgress::iteration(const std::string& identity, std::int64_t iteration) {
  const std::lock_guard lock(mutex_);
  for (auto& run : running_)
    if (run.first == identity) run.second = iteration;
  if (terminal_ && std::chrono::steady_clock::now() - last_draw_ >= kRedrawInterval) draw_bar();
}

void CampaignProgress::finished(const std::string& identity, double cost, double seconds) {
  const std::lock_guard lock(mutex_);
  ++done_;
  ++done_here_;
  std::erase_if(running_, [&](const auto& run) { return run.first == identity; });
  if (terminal_) {
    draw_bar();
    return;
  }
  out_ << '[' << done_ << '/' << total_ << "] " << identity << ": cost " << format_number(cost, 8)
       << " in " << format_number(seconds * 1e3, 4) << " ms (" << timing() << ")\n"
       << std::flush;
}

void CampaignProgress::close() {
  const std::lock_guard lock(mutex_);
  if (terminal_) out_ << '\n' << std::flush;
}

}  // namespace columba::campaign
