#include "spirv/cache.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "base/atomic_file.h"
#include "base/input_file.h"
#include "fenyx/version.h"

namespace fenyx {

namespace {

// ---- SHA-256 (FIPS 180-4).
class Sha256 {
 public:
  void update(const void* data, size_t size) {
    const auto* p = static_cast<const uint8_t*>(data);
    total_ += size;
    if (used_ > 0) {
      const size_t take = std::min(size, sizeof buffer_ - used_);
      std::memcpy(buffer_ + used_, p, take);
      used_ += take;
      p += take;
      size -= take;
      if (used_ < sizeof buffer_) return;
      block(buffer_);
      used_ = 0;
    }
    for (; size >= 64; p += 64, size -= 64) block(p);
    std::memcpy(buffer_, p, size);
    used_ = size;
  }
  std::array<uint8_t, 32> finish() {
    const uint64_t bits = total_ * 8;
    const uint8_t one = 0x80, zero = 0;
    update(&one, 1);
    while (used_ != 56) update(&zero, 1);
    uint8_t length[8];
    for (int i = 0; i < 8; ++i) length[i] = uint8_t(bits >> (56 - 8 * i));
    update(length, 8);
    std::array<uint8_t, 32> out{};
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 4; ++j) out[size_t(4 * i + j)] = uint8_t(h_[i] >> (24 - 8 * j));
    return out;
  }

 private:
  static uint32_t rotr(uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }
  void block(const uint8_t* p) {
    static constexpr uint32_t k[64] = {
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
        0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
        0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
        0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
        0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
        0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
        0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};
    uint32_t w[64];
    for (int i = 0; i < 16; ++i)
      w[i] = uint32_t(p[4 * i]) << 24 | uint32_t(p[4 * i + 1]) << 16 | uint32_t(p[4 * i + 2]) << 8 |
             p[4 * i + 3];
    for (int i = 16; i < 64; ++i) {
      const uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    uint32_t a = h_[0], b = h_[1], c = h_[2], d = h_[3], e = h_[4], f = h_[5], g = h_[6], h = h_[7];
    for (int i = 0; i < 64; ++i) {
      const uint32_t t1 = h + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + k[i] + w[i];
      const uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      h = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = b;
      b = a;
      a = t1 + t2;
    }
    h_[0] += a, h_[1] += b, h_[2] += c, h_[3] += d, h_[4] += e, h_[5] += f, h_[6] += g, h_[7] += h;
  }

  uint32_t h_[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                    0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  uint8_t buffer_[64];
  size_t used_ = 0;
  uint64_t total_ = 0;
};

std::string hex(const uint8_t* p, size_t n) {
  static const char digits[] = "0123456789abcdef";
  std::string s(2 * n, '0');
  for (size_t i = 0; i < n; ++i) {
    s[2 * i] = digits[p[i] >> 4];
    s[2 * i + 1] = digits[p[i] & 15];
  }
  return s;
}

// The payload's checksum: a fast 64-bit mix (corruption, not adversaries, is what it detects; the
// key is the SHA-256).
uint64_t checksum(const uint8_t* p, size_t n) {
  uint64_t h = 0x9e3779b97f4a7c15ull ^ n;
  for (size_t i = 0; i < n; ++i) {
    h = (h ^ p[i]) * 0x100000001b3ull;
    if ((i & 7) == 7) h ^= h >> 29;
  }
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  return h ^ (h >> 33);
}

// An entry file: this header, then wordCount SPIR-V words.
struct EntryHeader {
  char magic[8];  // "fxspv01\n"
  char key[64];   // the entry's own key, hex
  uint64_t wordCount;
  uint64_t payloadChecksum;
  uint64_t headerChecksum;  // of the fields above
};
constexpr char kMagic[8] = {'f', 'x', 's', 'p', 'v', '0', '1', '\n'};
constexpr uint32_t kSpirvMagic = 0x07230203;

uint64_t headerChecksum(const EntryHeader& h) {
  return checksum(reinterpret_cast<const uint8_t*>(&h), offsetof(EntryHeader, headerChecksum));
}

// Through the one reader of input files (input_file.h): a FIFO or device planted in the cache folder
// is a miss, not a hang; so is a file over kMaxCacheEntryBytes.
bool readFile(const std::string& path, std::string& out) {
  return bool(readInputFile(path, kMaxCacheEntryBytes, out));
}

}  // namespace

std::string sha256Hex(std::string_view data) {
  Sha256 h;
  h.update(data.data(), data.size());
  const auto digest = h.finish();
  return hex(digest.data(), digest.size());
}

namespace {

// The entries as files: DIR/<2 hex digits>/<64 hex digits>, written atomically.
class FolderStore : public CacheStore {
 public:
  explicit FolderStore(std::string dir) : dir_(std::move(dir)) {}

  // "" when the folder is usable (created when missing), else why not.
  std::string open() {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (!std::filesystem::is_directory(dir_, ec))
      return "cache directory '" + dir_ + "' cannot be created" + (ec ? ": " + ec.message() : std::string());
    // Tell backup and archiving tools that this is a cache (https://bford.info/cachedir/).
    const std::string tag = dir_ + "/CACHEDIR.TAG";
    if (::access(tag.c_str(), F_OK) != 0) {
      const int fd = ::open(tag.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
      if (fd >= 0) {
        const char text[] =
            "Signature: 8a477f597d28d172789f06886806bc55\n# The fenyx compile cache (fenyx compile "
            "--cache).\n";
        writeAllTo(fd, text, sizeof text - 1);
        ::close(fd);
      }
    }
    return "";
  }

  std::optional<std::string> get(const std::string& key) override {
    std::string bytes;
    if (!readFile(pathOf(key), bytes)) return std::nullopt;
    return bytes;
  }

  bool put(const std::string& key, const std::string& bytes) override {
    const std::string target = pathOf(key);  // before the temporary: nothing may throw once it exists
    const std::string sub = dir_ + "/" + key.substr(0, 2);
    if (::mkdir(sub.c_str(), 0755) != 0 && errno != EEXIST) return false;
    // Through the one atomic writer (base/atomic_file.h): concurrent runs sharing the folder only
    // ever see whole entries. No fsync: an entry is checksummed, and a torn one is a miss.
    std::string error;
    return writeFileAtomic(target, bytes.data(), bytes.size(), error, {.sync = false});
  }

 private:
  std::string pathOf(const std::string& key) const { return dir_ + "/" + key.substr(0, 2) + "/" + key; }
  std::string dir_;
};

}  // namespace

SpirvCache::SpirvCache(std::string dir) {
  auto folder = std::make_unique<FolderStore>(std::move(dir));
  error_ = folder->open();
  store_ = std::move(folder);
}

SpirvCache::SpirvCache(std::unique_ptr<CacheStore> store) : store_(std::move(store)) {}

SpirvCache::~SpirvCache() = default;

std::string SpirvCache::keyOf(const StageJob& job) {
  Sha256 h;
  const std::string head = std::string("fenyx stage cache 1\nfenyx ") + FENYX_VERSION_STRING + "\nglslang " +
                           glslangVersion() + "\nSPIRV-Tools " + spirvToolsVersion() + "\npipeline " +
                           kSpirvPipelineRevision + "\nstage " + stageInfo(job.stage).name + "\nlanguage " +
                           languageInfo(job.language).target + "\noptimize " + (job.optimize ? "1" : "0") +
                           "\nsource " + std::to_string(job.source.size()) + "\n";
  h.update(head.data(), head.size());
  h.update(job.source.data(), job.source.size());
  const auto digest = h.finish();
  return hex(digest.data(), digest.size());
}

std::optional<std::vector<uint32_t>> SpirvCache::load(const std::string& key) {
  std::optional<std::string> stored = store_->get(key);
  if (!stored) {
    ++misses_;
    return std::nullopt;
  }
  const std::string& bytes = *stored;
  EntryHeader h{};
  bool ok = bytes.size() >= sizeof h;
  if (ok) {
    std::memcpy(&h, bytes.data(), sizeof h);
    ok = std::memcmp(h.magic, kMagic, sizeof kMagic) == 0 &&
         std::memcmp(h.key, key.data(), sizeof h.key) == 0 && h.headerChecksum == headerChecksum(h) &&
         h.wordCount > 0 && h.wordCount <= (bytes.size() - sizeof h) / 4 &&
         bytes.size() == sizeof h + h.wordCount * 4;
  }
  std::vector<uint32_t> words;
  if (ok) {
    words.resize(size_t(h.wordCount));
    std::memcpy(words.data(), bytes.data() + sizeof h, words.size() * 4);
    ok = words[0] == kSpirvMagic &&
         checksum(reinterpret_cast<const uint8_t*>(words.data()), words.size() * 4) == h.payloadChecksum;
  }
  if (!ok) {
    ++corrupt_;  // ignored; the stage compiles again and store() replaces the entry
    return std::nullopt;
  }
  ++hits_;
  return words;
}

bool SpirvCache::store(const std::string& key, const std::vector<uint32_t>& words) {
  if (!ok() || words.empty()) return false;
  EntryHeader h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  std::memcpy(h.key, key.data(), sizeof h.key);
  h.wordCount = words.size();
  h.payloadChecksum = checksum(reinterpret_cast<const uint8_t*>(words.data()), words.size() * 4);
  h.headerChecksum = headerChecksum(h);
  std::string entry(reinterpret_cast<const char*>(&h), sizeof h);
  entry.append(reinterpret_cast<const char*>(words.data()), words.size() * 4);
  if (!store_->put(key, entry)) {
    ++storeFailures_;
    return false;
  }
  ++stored_;
  return true;
}

SpirvCache::Stats SpirvCache::stats() const {
  return {hits_.load(), misses_.load(), corrupt_.load(), stored_.load(), storeFailures_.load()};
}

void StageCompiler::get(StageJob job, std::function<void(const SpirvResult&)> done) {
  ++requested_;
  // The memo key: the source with the stage's settings in front (distinct settings, distinct keys).
  std::string memoKey;
  memoKey.reserve(job.source.size() + 4);
  memoKey += char('0' + int(job.stage));
  memoKey += char('0' + int(job.language));
  memoKey += job.optimize ? '1' : '0';
  memoKey += '\n';
  memoKey += job.source;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    auto [it, fresh] = memo_.try_emplace(memoKey);
    Entry& e = it->second;
    if (!fresh && e.ready) {
      lock.unlock();
      done(e.result);  // entries are never changed once ready
      return;
    }
    try {
      e.waiters.push_back(std::move(done));
    } catch (const std::bad_alloc&) {  // nothing registered: the caller sees the exception
      if (fresh) memo_.erase(it);
      throw;
    }
    if (!fresh) return;
  }
  // `done` is registered from here on: running out of memory is its result, never an exception
  // (which would leave it and every later request of the same stage waiting forever).
  try {
    std::string key;
    if (cache_) {
      key = SpirvCache::keyOf(job);
      if (std::optional<std::vector<uint32_t>> words = cache_->load(key)) {
        SpirvResult r;
        r.ok = true;
        r.words = std::move(*words);
        complete(memoKey, std::move(r));
        return;
      }
    }
    ++compiled_;
    pool_.compile(std::move(job), [this, memoKey, key = std::move(key)](SpirvResult r) {
      // Runs on a pool thread, which no exception may leave (spirv.h): an entry that cannot be
      // stored for want of memory is only a later run's miss.
      if (cache_ && r.ok) {
        try {
          cache_->store(key, r.words);
        } catch (const std::bad_alloc&) {
        }
      }
      complete(memoKey, std::move(r));
    });
  } catch (const std::bad_alloc&) {
    SpirvResult r;
    r.outOfMemory = true;
    complete(memoKey, std::move(r));
  }
}

void StageCompiler::complete(const std::string& memoKey, SpirvResult result) {
  std::vector<std::function<void(const SpirvResult&)>> waiters;
  const SpirvResult* r = &result;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = memo_.find(memoKey);
    Entry& e = it->second;
    waiters.swap(e.waiters);
    if (result.outOfMemory) {
      memo_.erase(it);  // not the stage's fault: a later request of it compiles it again
    } else {
      e.result = std::move(result);
      e.ready = true;
      r = &e.result;
    }
  }
  for (auto& w : waiters) w(*r);
}

}  // namespace fenyx
