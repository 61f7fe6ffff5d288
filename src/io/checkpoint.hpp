// Checkpoints: a complete, binary snapshot of a run (its Simulation's RestartState, the
// stop criterion's window, the command and its options as JSON) from which `--resume`
// continues bitwise as if never stopped. Written atomically (temp + rename), so a run killed
// while writing leaves the previous checkpoint whole; a checksum closes the file, so a
// damaged one is refused instead of resumed.
// Layout (README, "checkpoint.bin"): the 8 bytes "RDEMCKPT", a uint32 version, a uint32
// 0x01020304 (byte order: only the machine's own is read), then the fields in the order of
// writeCheckpoint, doubles as IEEE-754 binary64, and a final uint64 FNV-1a of all bytes before.
#pragma once

#include <cstdint>
#include <string>

#include "simulation/restart_state.hpp"
#include "simulation/stop_criterion.hpp"

namespace rdem {

struct Checkpoint {
  std::string command;  ///< "compact" or "run": which command may resume it
  std::string options;  ///< that command's options, JSON (app/ writes and reads them)
  RestartState simulation;
  StopCriterion::State stop;  ///< empty for `run`
  /// Wall time of the run from its start to this checkpoint, over all its legs, so that a
  /// resumed compaction reports the whole cost. Version 3; read as 0 from older files.
  double wallSeconds = 0.0;
  /// Where a command of several phases is (JSON; empty in its first phase): a compaction's
  /// record of its soft phase once its contacts are stiffened (run/compaction_run.hpp).
  /// Version 7; read as empty from older files.
  std::string phase{};
};

/// The checkpoint file of an output directory.
std::string checkpointPath(const std::string& directory);

std::string encodeCheckpoint(const Checkpoint& checkpoint);
/// The checksum that closes a checkpoint: FNV-1a (64 bits) of every byte before it.
std::uint64_t checkpointChecksum(const char* data, size_t size);
/// Throws InputError(fileName, 0, field, why) on a truncated, damaged or foreign file.
Checkpoint decodeCheckpoint(const std::string& bytes, const std::string& fileName);

void writeCheckpoint(const std::string& path, const Checkpoint& checkpoint);
Checkpoint readCheckpoint(const std::string& path);

}  // namespace rdem
