// The most OpenMP threads a run accepts (--threads, threads= in Python): each thread costs a
// buffer per stage of the step.
#pragma once

namespace rdem {

inline constexpr int kMaxThreads = 1024;

}  // namespace rdem
