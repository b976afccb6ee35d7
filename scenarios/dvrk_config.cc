#include "scenarios/dvrk_config.h"

#include <algorithm>
#include <map>
#include <optional>

#include "dataset/files.h"
#include "scenarios/jsonc.h"

namespace rigidcal::scenarios {
namespace {

using jsonc::Edit;
using jsonc::Kind;
using jsonc::Member;
using jsonc::Quote;
using jsonc::Value;

constexpr const char* kSystemSchemaId = "dvrk-system.schema.json";  // 2.4's system.cpp checks it
constexpr const char* kSystemSchemaVersion = "1";

// The keys that differ between the two versions.
struct Keys {
  const char* base_frame;
  const char* reference_frame;
  const char* other_base_frame;  // the other version's key, refused where it would be ignored
  const char* arm_file;          // where SUJ_Fixed names its file
  const char* version_name;
  const char* other_option;  // how to export for the other version
};

Keys KeysOf(DvrkVersion version) {
  if (version == DvrkVersion::k2_4) {
    return {"base_frame", "reference_frame", "base-frame",
            "arm_file",   "dVRK 2.4",        "--format dvrk-2.3 --console FILE"};
  }
  return {"base-frame", "reference-frame", "base_frame",
          "arm",        "dVRK 2.3",        "--format dvrk-2.4 --system FILE"};
}

[[noreturn]] void Fail(const std::filesystem::path& file, int line, const std::string& message) {
  throw DvrkConfigError(file.string() + (line > 0 ? ":" + std::to_string(line) : "") + ": " +
                        message);
}

const Member* FindMember(const Value& object, const std::string& key) {
  for (const Member& member : object.members) {
    if (member.key == key) return &member;
  }
  return nullptr;
}

std::string StringOf(const Value* value) {
  return value != nullptr && value->IsString() ? value->text : "";
}

// What marks a file as one version or the other, for the message that refuses it.
std::string WhyLooksLike23(const Value& root) {
  for (const char* key : {"io", "psm-teleops", "ecm-teleop", "operator-present", "chatty"}) {
    if (root.Find(key) != nullptr) return std::string("it has the 2.3 key \"") + key + "\"";
  }
  if (const Value* arms = root.Find("arms"); arms != nullptr && arms->kind == Kind::kArray) {
    for (const Value& arm : arms->items) {
      for (const char* key : {"base-frame", "kinematic", "arm"}) {
        if (arm.Find(key) != nullptr) return std::string("an arm has the 2.3 key \"") + key + "\"";
      }
    }
  }
  return {};
}

// Checks the file is of the version asked for, by what its loader requires.
void CheckVersion(const Value& root, const std::filesystem::path& file, DvrkVersion version) {
  const Value* id = root.Find("$id");
  const Value* schema_version = root.Find("$version");
  if (version == DvrkVersion::k2_4) {
    if (id == nullptr) {
      const std::string why = WhyLooksLike23(root);
      Fail(file, root.line,
           std::string("no \"$id\": a dVRK 2.4 system file needs \"$id\": \"") + kSystemSchemaId +
               "\" and \"$version\": \"" + kSystemSchemaVersion +
               "\" (sawIntuitiveResearchKit share/schemas)" +
               (why.empty() ? ""
                            : "; this looks like a dVRK 2.3 console file (" + why +
                                  "): export it with --format dvrk-2.3 --console FILE"));
    }
    if (StringOf(id) != kSystemSchemaId) {
      Fail(file, id->line,
           "\"$id\" is " + (id->IsString() ? Quote(id->text) : id->text) + ", not \"" +
               kSystemSchemaId +
               "\": not a dVRK 2.4 system file (an arm or console "
               "file cannot take the base frames)");
    }
    if (schema_version == nullptr) {
      Fail(file, id->line,
           std::string("no \"$version\": the dVRK 2.4 system loader refuses the file without "
                       "\"$version\": \"") +
               kSystemSchemaVersion + "\"");
    }
    if (StringOf(schema_version) != kSystemSchemaVersion) {
      Fail(file, schema_version->line,
           "\"$version\" is " + schema_version->text +
               ", the dVRK 2.4 system loader reads only \"" + kSystemSchemaVersion +
               "\" (a string)");
    }
  } else if (id != nullptr || schema_version != nullptr) {
    const Value* marker = id != nullptr ? id : schema_version;
    Fail(file, marker->line,
         "has \"$id\" / \"$version\": a dVRK 2.4 system file, which a 2.3 console does not read; "
         "export "
         "it with --format dvrk-2.4 --system FILE");
  }
}

// An arm entry of the file's "arms" list.
struct ArmEntry {
  std::string name;
  const Value* value;
};

std::vector<ArmEntry> ArmEntries(const Value& root, const std::filesystem::path& file,
                                 const Value** arms_out) {
  const Value* arms = root.Find("arms");
  if (arms == nullptr)
    Fail(file, root.line, "no \"arms\" list: not a dVRK system/console file with arms");
  if (arms->kind != Kind::kArray) Fail(file, arms->line, "\"arms\" is not a list");
  *arms_out = arms;
  std::vector<ArmEntry> entries;
  std::map<std::string, int> seen;
  for (const Value& arm : arms->items) {
    if (arm.kind != Kind::kObject) Fail(file, arm.line, "an entry of \"arms\" is not an object");
    const Value* name = arm.Find("name");
    if (name == nullptr || !name->IsString())
      Fail(file, arm.line, "an arm without a \"name\" string");
    if (const auto it = seen.find(name->text); it != seen.end()) {
      Fail(file, arm.line,
           "a second arm named \"" + name->text + "\" (the first is on line " +
               std::to_string(it->second) + "): the dVRK console exits on a duplicate");
    }
    seen[name->text] = arm.line;
    entries.push_back({name->text, &arm});
  }
  return entries;
}

const ArmEntry* FindArm(const std::vector<ArmEntry>& entries, const std::string& name) {
  for (const ArmEntry& entry : entries) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

// Sets `key` of `object` to the value text `value_text` (written after `"key": `): the old value's
// span is replaced, or the member is inserted after the last one, on a line of its own at the
// members' indentation (after a `//` comment that ends the last member's line, which stays with
// the member it was written for).
std::vector<Edit> SetMember(const std::string& text, const Value& object, const std::string& key,
                            const std::string& value_text) {
  if (const Member* member = FindMember(object, key)) {
    return {{member->get().begin, member->get().end, value_text}};
  }
  if (object.members.empty()) {
    return {{object.begin + 1, object.begin + 1, Quote(key) + ": " + value_text}};
  }
  const Member& last = object.members.back();
  const std::size_t end = last.get().end;
  const std::string member_text = Quote(key) + ": " + value_text;
  if (jsonc::LineOf(text, last.key_begin) == jsonc::LineOf(text, object.begin)) {
    return {{end, end, ", " + member_text}};
  }
  const std::string indent = jsonc::IndentOf(text, last.key_begin);
  std::size_t after = end;
  while (after < text.size() && (text[after] == ' ' || text[after] == '\t')) ++after;
  if (text.compare(after, 2, "//") == 0) {
    std::size_t line_end = std::min(text.find('\n', after), text.size());
    if (line_end > after && text[line_end - 1] == '\r')
      --line_end;  // a CRLF file keeps its line ends
    return {{end, end, ","}, {line_end, line_end, "\n" + indent + member_text}};
  }
  return {{end, end, ",\n" + indent + member_text}};
}

// The text of a fixed base frame, for a member whose key line is indented by `indent`.
std::string FixedBaseFrameText(const Keys& keys, const std::string& reference,
                               const Eigen::Isometry3d& X, const std::string& indent) {
  const std::string inner = indent + "    ";
  const std::string transform_key = Quote("transform") + ": ";
  return "{\n" + inner + Quote(keys.reference_frame) + ": " + Quote(reference) + ",\n" + inner +
         transform_key + MatrixText(X, inner + std::string(transform_key.size() + 1, ' ')) + "\n" +
         indent + "}";
}

std::string ComponentBaseFrameText(const std::string& component, const std::string& interface) {
  return "{" + Quote("component") + ": " + Quote(component) + ", " + Quote("interface") + ": " +
         Quote(interface) + "}";
}

void Append(std::vector<Edit>* edits, const std::vector<Edit>& more) {
  edits->insert(edits->end(), more.begin(), more.end());
}

bool IsSujType(const std::string& type) {
  return type == "SUJ_Fixed" || type == "SUJ_Classic" || type == "SUJ_Si";
}

}  // namespace

std::string MatrixText(const Eigen::Isometry3d& X, const std::string& indent) {
  std::string out = "[";
  for (int r = 0; r < 4; ++r) {
    if (r > 0) out += ",\n" + indent;
    out += "[";
    for (int c = 0; c < 4; ++c) {
      if (c > 0) out += ", ";
      // The last row is exactly 0 0 0 1 (an Isometry's matrix may carry -0 or rounding there).
      const double value = r == 3 ? (c == 3 ? 1.0 : 0.0) : X.matrix()(r, c);
      out += dataset::FormatNumber(value == 0.0 ? 0.0 : value);
    }
    out += "]";
  }
  return out + "]";
}

std::string SujFixedText(const std::vector<DvrkArmFrame>& frames, const std::string& comment) {
  std::string out;
  if (!comment.empty()) out += "// " + comment + "\n";
  out += "{\n    \"arms\": [\n";
  const char* names[] = {"ECM", "PSM1", "PSM2",
                         "PSM3"};  // exactly these four (SUJFixed::Configure)
  for (int i = 0; i < 4; ++i) {
    const DvrkArmFrame* frame = nullptr;
    for (const DvrkArmFrame& f : frames) {
      if (f.arm == names[i]) frame = &f;
    }
    out += "        {\"name\": " + Quote(names[i]);
    if (frame != nullptr) {
      const std::string key = ",\n         \"measured_cp\": ";
      out += key + MatrixText(frame->X,
                              std::string(9 + std::string("\"measured_cp\": ").size() + 1, ' '));
    }
    out += i < 3 ? "},\n" : "}\n";
  }
  return out + "    ]\n}\n";
}

DvrkPatchResult PatchDvrkConfiguration(const std::string& text, const std::filesystem::path& file,
                                       const std::vector<DvrkArmFrame>& frames,
                                       const DvrkPatchOptions& options) {
  const Value root = jsonc::Parse(text, file);
  if (root.kind != Kind::kObject) Fail(file, root.line, "the top level is not an object");
  CheckVersion(root, file, options.version);
  const Keys keys = KeysOf(options.version);
  const Value* arms = nullptr;
  const std::vector<ArmEntry> entries = ArmEntries(root, file, &arms);

  DvrkPatchResult result;
  std::vector<Edit> edits;
  // A base frame under the other version's key is ignored by this loader: refuse rather than
  // leave a dead key beside the one written.
  for (const ArmEntry& entry : entries) {
    if (const Value* other = entry.value->Find(keys.other_base_frame)) {
      Fail(file, other->line,
           "arm \"" + entry.name + "\" has \"" + keys.other_base_frame + "\", which " +
               keys.version_name + " ignores without a word (it reads \"" + keys.base_frame +
               "\"): is this file for the other version (" + keys.other_option +
               ")? Else remove the key");
    }
  }
  for (const DvrkArmFrame& frame : frames) {
    if (FindArm(entries, frame.arm) == nullptr) {
      Fail(file, arms->line,
           "no arm named \"" + frame.arm +
               "\" in \"arms\", but the calibration has it: add its "
               "entry to the file first (the base frame goes into the arm's own entry)");
    }
  }

  if (options.setup == DvrkSetup::kFixedTransforms) {
    for (const DvrkArmFrame& frame : frames) {
      const ArmEntry* entry = FindArm(entries, frame.arm);
      const Member* existing = FindMember(*entry->value, keys.base_frame);
      const std::string indent =
          existing != nullptr
              ? jsonc::IndentOf(text, existing->key_begin)
              : (entry->value->members.empty()
                     ? std::string()
                     : jsonc::IndentOf(text, entry->value->members.back().key_begin));
      Append(&edits,
             SetMember(text, *entry->value, keys.base_frame,
                       FixedBaseFrameText(keys, options.reference_frame_name, frame.X, indent)));
      result.notes.push_back(frame.arm + ": " + keys.base_frame + " " +
                             (existing ? "replaced" : "added") + " (reference frame \"" +
                             options.reference_frame_name + "\")");
    }
  } else {
    bool has_ecm = false;
    for (const DvrkArmFrame& frame : frames) has_ecm = has_ecm || frame.arm == "ECM";
    if (!has_ecm) {
      Fail(file, 0,
           "the SUJ_Fixed route needs the ECM's registration (the PSMs are placed relative to the "
           "ECM tip); the calibration has no ECM");
    }
    // The setup-joint component: reuse the file's, or add one.
    const ArmEntry* suj = nullptr;
    for (const ArmEntry& entry : entries) {
      if (IsSujType(StringOf(entry.value->Find("type")))) {
        if (suj != nullptr)
          Fail(file, entry.value->line, "a second SUJ arm \"" + entry.name + "\"");
        suj = &entry;
      }
    }
    const std::string new_suj_entry_body = Quote("type") + ": " + Quote("SUJ_Fixed") + ", " +
                                           Quote(keys.arm_file) + ": " +
                                           Quote(options.suj_fixed_file);
    std::string suj_name = "SUJ";
    if (suj == nullptr) {
      if (FindArm(entries, suj_name) != nullptr) {
        Fail(file, FindArm(entries, suj_name)->value->line,
             "an arm named \"SUJ\" that is not of an SUJ type");
      }
      const std::string entry_text =
          "{" + Quote("name") + ": " + Quote(suj_name) + ", " + new_suj_entry_body + "}";
      if (arms->items.empty()) {
        edits.push_back({arms->begin + 1, arms->begin + 1, entry_text});
      } else {
        // Before the first arm, at its indentation, so that SUJ comes first as in the dVRK's
        // examples.
        const Value& first = arms->items.front();
        const bool same_line = jsonc::LineOf(text, first.begin) == jsonc::LineOf(text, arms->begin);
        const std::string separator = same_line ? ", " : ",\n" + jsonc::IndentOf(text, first.begin);
        edits.push_back({first.begin, first.begin, entry_text + separator});
      }
      result.notes.push_back("SUJ: SUJ_Fixed arm added, reading " + options.suj_fixed_file);
    } else {
      suj_name = suj->name;
      const std::string type = StringOf(suj->value->Find("type"));
      if (type != "SUJ_Fixed") {
        if (!options.replace_suj) {
          Fail(file, suj->value->line,
               "arm \"" + suj->name + "\" is " + type +
                   ": its setup joints' potentiometers give the base frames "
                   "(to about 5 cm). To use this calibration instead, pass --replace-suj: the "
                   "entry becomes SUJ_Fixed, "
                   "valid while the setup joints are not moved (record and calibrate again after "
                   "moving them)");
        }
        edits.push_back(
            {suj->value->begin, suj->value->end,
             "{" + Quote("name") + ": " + Quote(suj_name) + ", " + new_suj_entry_body + "}"});
        result.notes.push_back(suj_name + ": " + type + " replaced by SUJ_Fixed, reading " +
                               options.suj_fixed_file);
      } else {
        // 2.3 also reads the deprecated "kinematic"; replace whichever names the file.
        const char* file_key = keys.arm_file;
        if (options.version == DvrkVersion::k2_3 && suj->value->Find("arm") == nullptr &&
            suj->value->Find("kinematic") != nullptr) {
          file_key = "kinematic";
        }
        Append(&edits, SetMember(text, *suj->value, file_key, Quote(options.suj_fixed_file)));
        result.notes.push_back(suj_name + ": SUJ_Fixed now reads " + options.suj_fixed_file);
      }
    }
    for (const DvrkArmFrame& frame : frames) {
      const ArmEntry* entry = FindArm(entries, frame.arm);
      const bool existed = FindMember(*entry->value, keys.base_frame) != nullptr;
      Append(&edits, SetMember(text, *entry->value, keys.base_frame,
                               ComponentBaseFrameText(suj_name, frame.arm)));
      result.notes.push_back(frame.arm + ": " + keys.base_frame + " " +
                             (existed ? "replaced by" : "set to") + " {component: " + suj_name +
                             ", interface: " + frame.arm + "}");
    }
    for (const char* name : {"PSM1", "PSM2", "PSM3"}) {
      bool calibrated = false;
      for (const DvrkArmFrame& frame : frames) calibrated = calibrated || frame.arm == name;
      if (!calibrated && FindArm(entries, name) != nullptr) {
        result.notes.push_back(std::string(name) +
                               ": in the file but not calibrated: left as it was, and its "
                               "suj-fixed entry has no measured_cp");
      }
    }
    result.suj_fixed_text = SujFixedText(frames, options.suj_fixed_comment);
  }
  result.text = jsonc::ApplyEdits(text, edits);
  // The patched text must still parse, with the arms where they were: a last guard of the patch.
  (void)jsonc::Parse(result.text, file);
  return result;
}

}  // namespace rigidcal::scenarios
