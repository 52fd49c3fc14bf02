#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/transcription.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::app {

// `rosto render`: frames of a transcription and/or a contact sheet of a base.
int commandRender(const std::vector<std::string>& args, std::istream& in, std::ostream& out);

// All visemes of `base`, composited on the face and labelled with index and name, in one PNG.
void writeContactSheet(const ImageBase& base, const PhoneticTables& tables,
                       const std::filesystem::path& file);

// `rosto phones`, `rosto say`, `rosto normalize`.
int commandPhones(const std::vector<std::string>& args, std::istream& in, std::ostream& out);
int commandSay(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
               std::ostream& err);
int commandNormalize(const std::vector<std::string>& args, std::ostream& out);
std::string formatPlainPhones(const Transcription& t);

// Writes DIR/frame_00000.png... for the whole track at `fps` (the folder must exist); returns
// how many.
long writeFrames(const VisemeTrack& track, const ImageBase& base, double fps,
                 const std::filesystem::path& dir);

// Refuses to replace what the user has: a file that exists, unless `force`.
void checkCanWrite(const std::filesystem::path& file, bool force);

}  // namespace rosto::app
