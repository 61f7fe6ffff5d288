// A deterministic mutation fuzzer for the targets of fuzz/ (their LLVMFuzzerTestOneInput),
// for builds without libFuzzer (any compiler; CI's asan-ubsan build). Not coverage-guided:
// it mutates the seed corpus blindly, with the edits that find reader bugs (bit flips, byte
// insertions and deletions, repeated chunks, splices of two inputs, numbers replaced by the
// values that overflow conversions, deep nesting), seeded so that a run is reproducible.
//   fuzz_<target> FILE|DIR...                      run each input once (regression mode)
//   fuzz_<target> [--seconds S] [--runs N] [--seed K] [--crash-dir D] DIR...
//   fuzz_<target> --seed K --write-run N [--crash-dir D] DIR...   write mutation N of seed K to
//                                                                 D/run-K-N (to keep a finding)
// An input that crashes the target (a sanitizer report, a signal, an escaping exception) is
// written to D/crash-<seed>-<run> before the process dies; rerun it to reproduce.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size);
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace {

namespace fs = std::filesystem;

std::string current;    // the input being run
std::string crashPath;  // where it goes if the process dies
bool saving = false;

void saveCurrent() {
  if (saving || crashPath.empty()) return;
  saving = true;
  if (FILE* f = std::fopen(crashPath.c_str(), "wb")) {
    std::fwrite(current.data(), 1, current.size(), f);
    std::fclose(f);
    std::fprintf(stderr, "fuzz: the input that crashed is in %s\n", crashPath.c_str());
  }
}

void onSignal(int signalNumber) {
  saveCurrent();
  ::signal(signalNumber, SIG_DFL);
  ::raise(signalNumber);
}

void onTerminate() {
  std::fprintf(stderr, "fuzz: an exception escaped the target");
  if (std::exception_ptr e = std::current_exception()) {
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& x) {
      std::fprintf(stderr, ": %s", x.what());
    } catch (...) {
    }
  }
  std::fprintf(stderr, "\n");
  saveCurrent();
  std::abort();
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void run(const std::string& input) {
  current = input;
  // A target taking a whole minute on one input is a finding too (super-linear work).
  ::alarm(60);
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
  ::alarm(0);
}

/// The edits of one mutation round.
class Mutator {
 public:
  Mutator(std::uint64_t seed, const std::vector<std::string>& corpus) : rng_(seed), corpus_(corpus) {}

  std::string mutate(std::string s) {
    const int edits = 1 + static_cast<int>(below(4));
    for (int e = 0; e < edits; ++e) edit(s);
    if (s.size() > kMaxSize) s.resize(kMaxSize);
    return s;
  }

 private:
  static constexpr size_t kMaxSize = 200 * 1024;

  size_t below(size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(rng_); }

  void edit(std::string& s) {
    static const std::vector<std::string> numbers = {"0",
                                                     "-0",
                                                     "1",
                                                     "-1",
                                                     "2",
                                                     "1e309",
                                                     "-1e309",
                                                     "1e308",
                                                     "1e-308",
                                                     "5e-324",
                                                     "1e300",
                                                     "nan",
                                                     "inf",
                                                     "-inf",
                                                     "2147483647",
                                                     "2147483648",
                                                     "-2147483649",
                                                     "4294967295",
                                                     "4294967296",
                                                     "4294967300",
                                                     "9223372036854775807",
                                                     "9223372036854775808",
                                                     "-9223372036854775808",
                                                     "18446744073709551616",
                                                     "0.5",
                                                     "1e-300",
                                                     "3e38",
                                                     "1e8",
                                                     "100000000",
                                                     "65536",
                                                     "0x7fffffff",
                                                     "1.7976931348623157e308"};
    static const std::vector<std::string> tokens = {
        "[",          "]",          "{",          "}",           "[[",          "]]",
        "=",          "\"",         "'",          ",",           "\n",          "#",
        ".",          "\\",         "\0",         "<",           ">",           " ",
        "\t",         "\r\n",       "\"\"\"",     "[[shape]]\n", "[[grain]]\n", "[[insert]]\n",
        "[[wall]]\n", "[sphere]\n", "f ",         "v ",          "l ",          "nv ",
        "ne ",        "nf ",        "Particles ", "nDriven ",    "shapeFile ",  "Interactions ",
        "name ",      "radius "};
    if (s.empty()) {
      s = numbers[below(numbers.size())];
      return;
    }
    switch (below(10)) {
      case 0:  // flip a bit
        s[below(s.size())] ^= static_cast<char>(1u << below(8));
        break;
      case 1:  // set a byte
        s[below(s.size())] = static_cast<char>(below(256));
        break;
      case 2: {  // delete a range
        const size_t at = below(s.size()), n = 1 + below(std::min<size_t>(64, s.size() - at));
        s.erase(at, n);
        break;
      }
      case 3: {  // insert random bytes
        std::string bytes(1 + below(8), '\0');
        for (char& c : bytes) c = static_cast<char>(below(256));
        s.insert(below(s.size() + 1), bytes);
        break;
      }
      case 4: {  // repeat a chunk many times (long lines, repeated faces, many vertices)
        const size_t at = below(s.size()), n = 1 + below(std::min<size_t>(256, s.size() - at));
        const std::string chunk = s.substr(at, n);
        std::string repeated;
        for (size_t k = 0, times = 2 + below(200); k < times; ++k) repeated += chunk;
        s.insert(at, repeated);
        break;
      }
      case 5: {  // splice with another input
        const std::string& other = corpus_[below(corpus_.size())];
        if (other.empty()) break;
        const size_t cut = below(s.size()), from = below(other.size());
        s = s.substr(0, cut) + other.substr(from);
        break;
      }
      case 6:  // insert a token
        s.insert(below(s.size() + 1), tokens[below(tokens.size())]);
        break;
      case 7: {  // nest deeply
        const size_t depth = 1 + below(20000);
        const char open = below(2) ? '[' : '{';
        s.insert(below(s.size() + 1), "x = " + std::string(depth, open));
        break;
      }
      default: {  // replace a number by one that overflows conversions
        std::vector<size_t> starts;
        for (size_t k = 0; k < s.size(); ++k)
          if ((s[k] >= '0' && s[k] <= '9') && (k == 0 || !(s[k - 1] >= '0' && s[k - 1] <= '9'))) starts.push_back(k);
        if (starts.empty()) {
          s.insert(below(s.size() + 1), numbers[below(numbers.size())]);
          break;
        }
        const size_t at = starts[below(starts.size())];
        size_t end = at;
        while (end < s.size() &&
               (std::isalnum(static_cast<unsigned char>(s[end])) || s[end] == '.' || s[end] == '-' || s[end] == '+'))
          ++end;
        s.replace(at, end - at, numbers[below(numbers.size())]);
        break;
      }
    }
  }

  std::mt19937_64 rng_;
  const std::vector<std::string>& corpus_;
};

}  // namespace

int main(int argc, char** argv) {
  double seconds = 0.0;
  long runs = 0, writeRun = -1;
  std::uint64_t seed = 1;
  std::string crashDirectory = ".";
  std::vector<fs::path> inputs;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) {
        std::cerr << "fuzz: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++k];
    };
    if (a == "--seconds")
      seconds = std::atof(value().c_str());
    else if (a == "--runs")
      runs = std::atol(value().c_str());
    else if (a == "--seed")
      seed = std::strtoull(value().c_str(), nullptr, 10);
    else if (a == "--crash-dir")
      crashDirectory = value();
    else if (a == "--write-run")
      writeRun = std::atol(value().c_str());
    else
      inputs.emplace_back(a);
  }
  std::vector<std::string> corpus;
  for (const fs::path& p : inputs) {
    if (fs::is_directory(p)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());  // the same order everywhere
      for (const fs::path& f : files) corpus.push_back(slurp(f));
    } else {
      corpus.push_back(slurp(p));
    }
  }
  if (corpus.empty()) {
    std::cerr << "fuzz: no input (give files or folders of the seed corpus)\n";
    return 2;
  }
  std::set_terminate(onTerminate);
  for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGALRM}) ::signal(s, onSignal);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(saveCurrent);

  if (writeRun >= 0) {  // the same mutations as a run, without running them
    Mutator mutator(seed, corpus);
    std::string input;
    for (long k = 0; k <= writeRun; ++k) input = mutator.mutate(corpus[k % corpus.size()]);
    const fs::path out = fs::path(crashDirectory) / ("run-" + std::to_string(seed) + "-" + std::to_string(writeRun));
    std::ofstream(out, std::ios::binary) << input;
    std::cerr << "fuzz: wrote " << out.string() << "\n";
    return 0;
  }
  // Every input of the corpus as it is, then (when asked) mutations of them.
  crashPath = (fs::path(crashDirectory) / ("crash-seed-" + std::to_string(seed))).string();
  for (const std::string& input : corpus) run(input);
  Mutator mutator(seed, corpus);
  const auto start = std::chrono::steady_clock::now();
  long done = 0;
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  while ((runs > 0 && done < runs) || (seconds > 0.0 && elapsed() < seconds)) {
    crashPath = (fs::path(crashDirectory) / ("crash-" + std::to_string(seed) + "-" + std::to_string(done))).string();
    run(mutator.mutate(corpus[done % corpus.size()]));
    ++done;
  }
  std::cerr << "fuzz: " << corpus.size() << " corpus inputs and " << done << " mutations in " << elapsed()
            << " s, seed " << seed << ": no crash\n";
  return 0;
}
