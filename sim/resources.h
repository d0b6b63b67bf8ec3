// The files the project ships under resources/ (tracks; the example session the build makes),
// found wherever the program is started from: beside the binary or one level up (the build
// tree's build/resources/), or in the source tree the binary was built from. The command
// line and the window both look them up here, so a name that works in one works in the other.
#pragma once
#include <string>

namespace scaffold::sim {

// The file `rel` ("resources/tracks/paper.json") names, as an absolute path; empty if none of
// the places above has it.
std::string findResource(const std::string& rel);
// findResource, or `rel` itself when it is nowhere (so that opening it names the file missing).
std::string resourcePath(const std::string& rel);
// The paper's track: its name as sessions record it, and where it is found.
inline constexpr const char* kDefaultTrackFile = "resources/tracks/paper.json";
std::string defaultTrackPath();

}  // namespace scaffold::sim
