#include "speech/vocabulary.hpp"

#include <algorithm>
#include <stdexcept>

namespace cubsim::speech {
namespace {

// Everyday words that none of the vocabularies or their unknown words say: the words' fillers,
// and the phrases' single-word ones (two phrases are single words, "ball" and "cube", and an
// unknown single word is heard as one of them unless a single-word filler lies nearer).
std::vector<std::string> single_word_fillers() {
  return {"cat",    "fish",   "milk",   "bread", "spoon",  "fork",  "hat",   "sock",  "bird",
          "car",    "train",  "sun",    "moon",  "star",   "key",   "bag",   "bed",   "clock",
          "cake",   "duck",   "egg",    "frog",  "hand",   "kite",  "leaf",  "nose",  "pig",
          "rain",   "ring",   "rock",   "sand",  "ship",   "snow",  "toy",   "wall",  "water",
          "purple", "pink",   "black",  "grey",  "doll",   "drum",  "hill",  "juice", "lion",
          "map",    "paper",  "plate",  "rope",  "salt",   "soap",  "tooth", "wheel", "garden",
          "pencil", "carrot", "button", "sugar", "flower", "kitten"};
}

Vocabulary words() {
  return {
      "words",
      {"apple", "ball", "banana", "blue",  "book",  "bottle", "bowl", "brown", "box",   "call",
       "chair", "cube", "cup",    "glass", "grass", "green",  "pen",  "red",   "table", "yellow"},
      {"dog", "house", "window", "orange", "seven", "river", "monkey", "lamp", "shoe", "tree"},
      single_word_fillers()};
}

Vocabulary phrases() {
  Vocabulary v{"phrases",
               {"small blue ball", "big blue ball", "small red ball", "big red ball", "blue cube",
                "red cube", "green cube", "big cube", "small cube", "big ball", "small ball",
                "ball", "cube"},
               {"yellow box", "green apple", "tall glass", "open the door", "white pen", "chair",
                "good morning", "teddy bear"},
               {"black cat",   "hot water",    "little bird",   "old car",     "pink flower",
                "soft bread",  "wooden spoon", "paper plate",   "red hat",     "blue cup",
                "big fish",    "small fish",   "green leaf",    "red car",     "blue sky",
                "small key",   "big ship",     "thank you",     "come here",   "one two three",
                "brown bag",   "cold milk",    "fast train",    "sunny day",   "my hand",
                "funny clown", "a new toy",    "purple grapes", "silver ring", "round table",
                "baby duck",   "red ribbon",   "blue pencil",   "big button",  "small cake",
                "green frog"}};
  const auto single = single_word_fillers();
  v.fillers.insert(v.fillers.end(), single.begin(), single.end());
  return v;
}

Vocabulary commands() {
  Vocabulary v{"commands",
               {},
               {"pick up the pen", "open the window", "orange box", "sit down", "push yellow chair",
                "hello robot", "throw the apple", "close the door"},
               {}};
  for (const char* object : {"blue ball", "red ball", "green ball", "blue cube", "red cube",
                             "green cube", "teddy bear"}) {
    const std::string o = object;
    for (const std::string& form : {o, "reach " + o, "grasp " + o, "drop " + o + " into basket"})
      v.labels.push_back(form);
  }
  return v;
}

}  // namespace

std::vector<std::string> vocabulary_names() {
  return {"words", "phrases", "commands"};
}

Vocabulary vocabulary(const std::string& name) {
  if (name == "words") return words();
  if (name == "phrases") return phrases();
  if (name == "commands") return commands();
  throw std::invalid_argument("no vocabulary '" + name + "': use words, phrases or commands");
}

std::string label_to_file_stem(const std::string& label) {
  std::string stem = label;
  std::replace(stem.begin(), stem.end(), ' ', '_');
  return stem;
}

std::string file_stem_to_label(const std::string& stem) {
  std::string label = stem;
  std::replace(label.begin(), label.end(), '_', ' ');
  return label;
}

}  // namespace cubsim::speech
