#include "spirv/stage_memo.h"

#include <new>

namespace fenyx {

std::string StageMemo::keyOf(const std::string& source, Stage stage, Language language, bool optimize) {
  // The settings in front, one character each (as StageCompiler's in-run memo): distinct settings
  // give distinct keys whatever the source.
  std::string key;
  key.reserve(source.size() + 4);
  key += char('0' + int(stage));
  key += char('0' + int(language));
  key += optimize ? '1' : '0';
  key += '\n';
  key += source;
  return key;
}

std::optional<std::vector<uint32_t>> StageMemo::find(const std::string& source, Stage stage,
                                                     Language language, bool optimize) {
  const std::string key = keyOf(source, stage, language, optimize);
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = index_.find(key);
  if (it == index_.end()) return std::nullopt;
  recent_.splice(recent_.begin(), recent_, it->second);  // iterators and keys stay valid
  return it->second->words;
}

void StageMemo::store(const std::string& source, Stage stage, Language language, bool optimize,
                      const std::vector<uint32_t>& words) noexcept {
  const size_t size = source.size() + 4 + words.size() * sizeof(uint32_t);
  if (size > budget_ / 8) return;
  try {
    Entry entry{keyOf(source, stage, language, optimize), words};
    const std::lock_guard<std::mutex> lock(mutex_);
    if (index_.count(entry.key)) return;  // another thread compiled it meanwhile: the same words
    recent_.push_front(std::move(entry));
    try {
      index_.emplace(recent_.front().key, recent_.begin());
    } catch (const std::bad_alloc&) {
      recent_.pop_front();
      return;
    }
    bytes_ += recent_.front().bytes();
    while (bytes_ > budget_) {
      bytes_ -= recent_.back().bytes();
      index_.erase(recent_.back().key);
      recent_.pop_back();
    }
  } catch (const std::bad_alloc&) {  // no room for the copy: not kept
  }
}

void StageMemo::clear() {
  const std::lock_guard<std::mutex> lock(mutex_);
  index_.clear();
  recent_.clear();
  bytes_ = 0;
}

void StageMemo::forget(Stage stage) {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = recent_.begin(); it != recent_.end();) {
    if (it->key[0] != char('0' + int(stage))) {
      ++it;
      continue;
    }
    bytes_ -= it->bytes();
    index_.erase(it->key);
    it = recent_.erase(it);
  }
}

size_t StageMemo::entries() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return recent_.size();
}

size_t StageMemo::bytes() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

StageMemo& StageMemo::process() {
  static StageMemo memo(kProcessBudgetBytes);
  return memo;
}

}  // namespace fenyx
