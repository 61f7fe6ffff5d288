// A ParaView data collection (.pvd): the list of a time series' files, each with the
// simulated time of its frame, which ParaView's animation uses as the time axis. File
// names are written as given (relative to the .pvd's folder); times with 17 digits.
#pragma once

#include <string>
#include <vector>

namespace rdem {

struct PvdEntry {
  double time = 0.0;
  std::string file;
};

std::string formatPvdCollection(const std::vector<PvdEntry>& entries);
/// The entries of a collection formatPvdCollection wrote (for a resumed run, which goes on
/// with the frames already written); lines it does not recognise are skipped.
std::vector<PvdEntry> parsePvdCollection(const std::string& text);

}  // namespace rdem
