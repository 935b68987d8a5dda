// goal_selection_pbs: hears every spoken command of a speech corpus with a speech model, as the
// speech plugin does, and records the PB it infers (what /speech/pb carries), the word heard and
// whether it was rejected: the heard PBs goal selection learns from (training voices) and is
// checked on (held-out voices).
//
//   goal_selection_pbs --speech-model models/commands.speech-model
//     --corpus /tmp/speech_work/commands --voices training --out heard_pbs_training.csv
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <microphone/wav_file.hpp>

#include "enactive/commands.hpp"
#include "enactive/heard_pbs.hpp"
#include "speech/corpus.hpp"
#include "speech/speech_evaluation.hpp"
#include "speech/speech_model.hpp"

namespace {

using namespace cubsim::enactive;
namespace speech = cubsim::speech;

// "training": voices the speech experiment trains on; "held-out": those it never does (the
// enactive evaluation's among them); `listed`, when given, keeps only these ACCENT+VARIANT.
bool wanted(const speech::CorpusEntry& entry, const std::string& voices,
            const std::vector<std::string>& listed) {
  if (!parse_command(entry.label)) return false;
  const bool held_out = speech::VoiceSplit{}.held_out(entry.voice);
  if (held_out != (voices == "held-out")) return false;
  if (listed.empty()) return true;
  const std::string name = speech::parse_voice(entry.voice).espeak_name();
  return std::find(listed.begin(), listed.end(), name) != listed.end();
}

HeardPb hear(const speech::SpeechModel& model, speech::FeatureExtractor& extractor,
             const speech::CorpusEntry& entry) {
  const auto clip = cubsim::audio::read_clip_at(entry.path, model.features().sample_rate);
  const speech::Recognition r = model.recognise(extractor.temporal_patterns(clip.samples));
  HeardPb row{entry.label, entry.voice, r.label, r.rejected, {0, 0}};
  if (r.pb.size() != kPbCount)
    throw std::runtime_error(entry.path.string() + ": no speech found in it");
  row.pb = r.pb;
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Records the PBs a speech model infers for the spoken commands of a corpus");
  std::filesystem::path speech_model, corpus, out;
  std::string voices = "training";
  std::vector<std::string> listed;
  app.add_option("--speech-model", speech_model, "speech model of the commands vocabulary")
      ->required();
  app.add_option("--corpus", corpus, "speech corpus folder (speech_corpus --vocabulary commands)")
      ->required();
  app.add_option("--voices", voices, "training or held-out")
      ->check(CLI::IsMember({"training", "held-out"}));
  app.add_option("--listed-voices", listed, "keep only these ACCENT+VARIANT voices")
      ->delimiter(',');
  app.add_option("--out", out, "CSV to write (command,voice,heard,rejected,pb1,pb2)")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const auto model = speech::load_speech_model(speech_model);
    speech::FeatureExtractor extractor(model.features());
    extractor.choose_warp_by(model.warp_criterion());  // every voice heard as a new one
    std::vector<speech::CorpusEntry> entries;
    for (const auto& entry : speech::list_corpus(corpus))
      if (wanted(entry, voices, listed)) entries.push_back(entry);
    if (entries.empty())
      throw std::runtime_error(corpus.string() + " holds no spoken command of the " + voices +
                               " voices asked for");
    const bool terminal = isatty(STDERR_FILENO);
    std::vector<HeardPb> rows;
    int acted_on = 0;
    for (const auto& entry : entries) {
      rows.push_back(hear(model, extractor, entry));
      acted_on += rows.back().acted_on();
      if (terminal) std::fprintf(stderr, "\rheard %zu/%zu", rows.size(), entries.size());
    }
    if (terminal) std::fprintf(stderr, "\n");
    write_heard_pbs(out, rows);
    std::printf(
        "{\n  \"utterances\": %zu,\n  \"heard_right\": %d,\n  \"heard_right_rate\": %.6g\n}\n",
        rows.size(), acted_on, static_cast<double>(acted_on) / static_cast<double>(rows.size()));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "goal_selection_pbs: %s\n", e.what());
    return 1;
  }
}
