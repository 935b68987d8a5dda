// Small text files of a corpus (phoneme alignments, the near words' index), written so that a
// crash never leaves half a file where a whole one was: a temporary file beside it, renamed.
#ifndef CUBSIM_SPEECH_TEXT_FILE_HPP
#define CUBSIM_SPEECH_TEXT_FILE_HPP

#include <filesystem>
#include <string>

namespace cubsim::speech {

// Throws std::runtime_error "PATH: cannot write the WHAT" when it cannot.
void write_text_atomically(const std::filesystem::path& path, const std::string& text,
                           const std::string& what);

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_TEXT_FILE_HPP
