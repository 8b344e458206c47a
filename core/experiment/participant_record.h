#pragma once
// A participant as a session records them (seed 001 §8.6): a pseudonymous ID, age, sex, glasses,
// handedness and consent, and the number that counterbalances protocol orders across
// participants. Names are never stored: an ID must look like a code (letters, digits, '-', '_',
// at most 16, with a digit), not like a name.
#include <cstdint>
#include <string>

namespace gazelab {

struct ParticipantRecord {
  std::string id;             // pseudonymous, e.g. P07
  int age = 0;                // years; 0: not given
  std::string sex = "undisclosed";        // female, male, other, undisclosed
  bool glasses = false;
  std::string handedness = "undisclosed"; // right, left, both, undisclosed
  bool consent = false;       // informed consent recorded by the operator
  int number = 0;             // counterbalancing row; by default the ID's digits (P07 -> 7)

  // Empty if the record can start a session, else what is wrong (names the field).
  std::string problem() const;
  // key = value lines (participant.txt in a session) and back; parse throws FileError.
  std::string toText() const;
  static ParticipantRecord parse(const std::string& text, const std::string& file_name);
};

// The ID's digits as a number (P07 -> 7); 0 when it has none.
int participantNumberFromId(const std::string& id);

}  // namespace gazelab
