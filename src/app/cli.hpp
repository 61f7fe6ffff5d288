// The rdem command line: sub-commands `run`, `shape-info`. Exit codes: 0 success,
// 1 simulation failure (blow-up), 2 bad input (nothing is written).
#pragma once

namespace rdem {

int runCommandLine(int argc, char** argv);

}  // namespace rdem
