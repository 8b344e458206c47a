#include "experiment/participant_record.h"

#include <algorithm>
#include <cctype>

#include "config/key_value_file.h"

namespace gazelab {

int participantNumberFromId(const std::string& id) {
  int n = 0;
  bool any = false;
  for (char c : id)
    if (std::isdigit(static_cast<unsigned char>(c)) && n < 100000000) {
      n = 10 * n + (c - '0');
      any = true;
    }
  return any ? n : 0;
}

std::string ParticipantRecord::problem() const {
  if (id.empty()) return "participant id: missing";
  if (id.size() > 16) return "participant id: at most 16 characters (a code such as P07, never a name)";
  for (char c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_')
      return "participant id: only letters, digits, '-' and '_' (a code such as P07, never a name)";
  if (std::none_of(id.begin(), id.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    return "participant id: needs a digit (a code such as P07, never a name)";
  if (age < 0 || age > 120) return "participant age: 0 (not given) or 1-120";
  if (sex != "female" && sex != "male" && sex != "other" && sex != "undisclosed") return "participant sex: female, male, other or undisclosed";
  if (handedness != "right" && handedness != "left" && handedness != "both" && handedness != "undisclosed")
    return "participant handedness: right, left, both or undisclosed";
  if (!consent) return "participant consent: not recorded (a session needs the participant's informed consent)";
  if (number < 0) return "participant number: must not be negative";
  return {};
}

std::string ParticipantRecord::toText() const {
  return "[participant]\nid = " + id + "\nage = " + std::to_string(age) + "\nsex = " + sex + "\nglasses = " + (glasses ? "yes" : "no") +
         "\nhandedness = " + handedness + "\nconsent = " + (consent ? "yes" : "no") + "\nnumber = " + std::to_string(number) + "\n";
}

ParticipantRecord ParticipantRecord::parse(const std::string& text, const std::string& file_name) {
  const KeyValueDocument doc = KeyValueDocument::parse(text, file_name);
  std::vector<FileIssue> issues;
  ParticipantRecord p;
  const auto sections = doc.sectionsOfType("participant");
  if (sections.size() != 1) throw FileError({{file_name, 0, "[participant]", "needs exactly one [participant] section"}});
  SectionReader r(doc, *sections.front(), issues);
  p.id = r.text("id");
  p.age = r.integer("age", 0, 0, 120);
  p.sex = r.word("sex", {"female", "male", "other", "undisclosed"}, std::string("undisclosed"));
  p.glasses = r.word("glasses", {"yes", "no"}, std::string("no")) == "yes";
  p.handedness = r.word("handedness", {"right", "left", "both", "undisclosed"}, std::string("undisclosed"));
  p.consent = r.word("consent", {"yes", "no"}) == "yes";
  p.number = r.integer("number", participantNumberFromId(p.id), 0);
  r.finish();
  if (!issues.empty()) throw FileError(issues);
  return p;
}

}  // namespace gazelab
