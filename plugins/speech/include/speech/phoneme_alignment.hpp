// Beyond the thesis: which sound a synthesised utterance says when, as espeak-ng reports it
// while it speaks. The corpus generator writes one `<label>__<voice>.phonemes` file beside each
// WAV file, one line per phoneme, "BEGIN END NAME" in seconds from the start of the WAV (its
// quiet lead-in included) and espeak-ng's phoneme mnemonic ("g", "r", "i:", "n"; a pause is
// "_" or "_:"). Lines starting with '#' are comments.
//
// Why: a template projection fitted on sound classes (phonemes) rather than on the steps of
// the vocabulary's words learns what tells sounds apart, which the words to reject share with
// the vocabulary (TemplateProjection::fit_labelled).
#ifndef CUBSIM_SPEECH_PHONEME_ALIGNMENT_HPP
#define CUBSIM_SPEECH_PHONEME_ALIGNMENT_HPP

#include <filesystem>
#include <string>
#include <vector>

namespace cubsim::speech {

struct PhonemeSpan {
  double begin = 0, end = 0;  // seconds
  std::string name;
  bool operator==(const PhonemeSpan&) const = default;
};

using PhonemeAlignment = std::vector<PhonemeSpan>;

// The alignment file beside a corpus WAV file: the same name ending in .phonemes.
std::filesystem::path alignment_path(const std::filesystem::path& wav);

// Every span shifted by `seconds` (the quiet put before a synthesised word).
PhonemeAlignment shifted(PhonemeAlignment alignment, double seconds);

// Writes atomically (a temporary file renamed). Throws naming the file when it cannot.
void write_alignment(const std::filesystem::path& path, const PhonemeAlignment& alignment);

// Throws std::runtime_error naming the file, the line and what is wrong with it when the file
// is missing or malformed: three fields, numbers, begin <= end, spans in order and not
// overlapping, a name without spaces.
PhonemeAlignment read_alignment(const std::filesystem::path& path);

// The name of the span holding `seconds`, or "" when none does.
std::string phoneme_at(const PhonemeAlignment& alignment, double seconds);

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_PHONEME_ALIGNMENT_HPP
