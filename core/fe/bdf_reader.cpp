#include "fe/bdf_reader.h"

#include <spdlog/spdlog.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "base/closest_match.h"
#include "fe/bdf_deck.h"
#include "fe/bdf_field.h"
#include "fe/beam_section.h"

namespace ftb::fe {

namespace {

using Field = BdfDeck::Field;

std::string upperCase(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return out;
}

std::string str(Id id) {
  return std::to_string(id);
}

bool allFinite(const Eigen::Vector3d& v) {
  return v.allFinite();
}

/// Names of the grid fields G1..G20 of CTETRA, CHEXA, CPENTA (fields 3..22), for messages.
constexpr const char* kSolidNodeNames[20] = {"G1",  "G2",  "G3",  "G4",  "G5",  "G6",  "G7",
                                             "G8",  "G9",  "G10", "G11", "G12", "G13", "G14",
                                             "G15", "G16", "G17", "G18", "G19", "G20"};
/// Names of the stress recovery point fields of PBAR and PBEAM (C1 .. F2, 8 fields).
constexpr const char* kStressPointNames[8] = {"C1", "C2", "D1", "D2", "E1", "E2", "F1", "F2"};

// ------------------------------------------------------------------------------------------
// CardReader: typed access to the fields of one card; every failure names file:line of the
// field, the card, its id, the field number and its name.
// ------------------------------------------------------------------------------------------
class CardReader {
 public:
  CardReader(const BdfDeck& deck, int card_index, std::vector<Field>& buffer)
      : deck_(deck),
        card_(deck.cards()[static_cast<std::size_t>(card_index)]),
        index_(card_index),
        fields_(buffer) {
    deck.fields(card_, fields_);
  }

  const std::string& name() const { return card_.name; }
  int cardIndex() const { return index_; }
  int size() const { return static_cast<int>(fields_.size()); }
  void setId(Id id) {
    id_ = id;
    has_id_ = true;
  }

  std::string_view text(int k) const {
    return k >= 1 && k <= size() ? fields_[static_cast<std::size_t>(k - 1)].text
                                 : std::string_view();
  }
  bool blank(int k) const { return text(k).empty(); }
  BdfField value(int k) const { return parseBdfField(text(k)); }

  SourceLocation where(int k) const {
    if (k >= 1 && k <= size()) return deck_.location(fields_[static_cast<std::size_t>(k - 1)].line);
    return deck_.location(k > size() ? card_.last_line : card_.first_line);
  }
  SourceLocation where() const { return deck_.location(card_.first_line); }

  std::string subject(int k = 0, const char* field_name = nullptr) const {
    std::string s = card_.name;
    if (has_id_) s += " " + str(id_);
    if (k > 0) {
      s += " field " + std::to_string(k);
      if (field_name != nullptr && *field_name != '\0') s += std::string(" (") + field_name + ")";
    }
    return s;
  }

  [[noreturn]] void fail(int k, const char* field_name, const std::string& message,
                         const std::string& hint = {}) const {
    throw InputError(where(k), subject(k, field_name), message, hint);
  }
  [[noreturn]] void failCard(const std::string& message, const std::string& hint = {}) const {
    throw InputError(where(), subject(), message, hint);
  }

  std::int64_t integer(int k, const char* name) const {
    const BdfField f = value(k);
    if (f.type == BdfFieldType::kInteger) return f.integer;
    if (f.type == BdfFieldType::kBlank) fail(k, name, "an integer is required here");
    wrongType(k, name, f, "an integer");
  }
  std::int64_t integerOr(int k, const char* name, std::int64_t fallback) const {
    return blank(k) ? fallback : integer(k, name);
  }
  /// A positive identification number.
  Id id(int k, const char* name) const {
    const std::int64_t v = integer(k, name);
    if (v <= 0) fail(k, name, "expected a positive id, found " + std::to_string(v));
    return v;
  }
  Id idOr(int k, const char* name, Id fallback) const { return blank(k) ? fallback : id(k, name); }
  /// An id of a coordinate system: 0 (basic) or positive.
  Id systemOr(int k, const char* name) const {
    const std::int64_t v = integerOr(k, name, 0);
    if (v < 0) fail(k, name, "expected a coordinate system id >= 0, found " + std::to_string(v));
    return v;
  }

  double real(int k, const char* name) const {
    const BdfField f = value(k);
    // An integer where a real belongs is accepted (Nastran itself is stricter).
    if (f.type == BdfFieldType::kReal || f.type == BdfFieldType::kInteger) return f.real;
    if (f.type == BdfFieldType::kBlank) fail(k, name, "a real number is required here");
    wrongType(k, name, f, "a real number");
  }
  double realOr(int k, const char* name, double fallback) const {
    return blank(k) ? fallback : real(k, name);
  }
  std::optional<double> realOpt(int k, const char* name) const {
    if (blank(k)) return std::nullopt;
    return real(k, name);
  }
  double nonNegative(int k, const char* name, double fallback = 0.0) const {
    const double v = realOr(k, name, fallback);
    if (v < 0.0) fail(k, name, "must not be negative, found " + std::string(text(k)));
    return v;
  }

  /// A character field in upper case ("" when blank).
  std::string word(int k, const char* name) const {
    const BdfField f = value(k);
    if (f.type == BdfFieldType::kBlank) return {};
    if (f.type != BdfFieldType::kCharacter) wrongType(k, name, f, "a name");
    return upperCase(text(k));
  }

  /// Component numbers: unique digits 1-6 (e.g. 123456), returned sorted (e.g. 312 -> 123).
  int components(int k, const char* name) const {
    const std::string_view t = text(k);
    if (t.empty()) fail(k, name, "component numbers (digits 1-6) are required here");
    bool seen[7] = {};
    for (char c : t) {
      if (c < '1' || c > '6') {
        fail(k, name,
             "'" + bdfPrintable(t) + "' is not a set of component numbers (unique digits 1-6)",
             c == '0' ? "scalar points (component 0) are not supported" : "");
      }
      if (seen[c - '0']) fail(k, name, "component " + std::string(1, c) + " is repeated");
      seen[c - '0'] = true;
    }
    int result = 0;
    for (int d = 1; d <= 6; ++d) {
      if (seen[d]) result = result * 10 + d;
    }
    return result;
  }
  int componentsOr(int k, const char* name, int fallback) const {
    return blank(k) ? fallback : components(k, name);
  }

  /// Fields after `last` must be blank.
  void endsAt(int last) const {
    for (int k = last + 1; k <= size(); ++k) {
      if (!blank(k)) {
        fail(k, "",
             "unexpected data '" + bdfPrintable(text(k)) + "': " + card_.name + " has " +
                 std::to_string(last) + " fields",
             kAlignmentHint);
      }
    }
  }
  /// Fields first..last are blank in the card's definition: data there is misplaced (usually
  /// shifted columns), and reading on would silently drop it.
  void blankFields(int first, int last, const std::string& hint = kAlignmentHint) const {
    for (int k = first; k <= last; ++k) {
      if (!blank(k)) {
        fail(k, "",
             "unexpected data '" + bdfPrintable(text(k)) + "': field " + std::to_string(k) +
                 " of " + card_.name + " must be blank",
             hint);
      }
    }
  }

 private:
  static constexpr const char* kAlignmentHint =
      "check the field alignment (8 columns per field in small-field format)";

  [[noreturn]] void wrongType(int k, const char* name, const BdfField& f,
                              const char* expected) const {
    const std::string found = "'" + bdfPrintable(text(k)) + "'";
    if (f.type == BdfFieldType::kInvalid) {
      fail(k, name, found + " is not a valid number (" + f.problem + "); expected " + expected);
    }
    fail(k, name, std::string("expected ") + expected + ", found " + found);
  }

  const BdfDeck& deck_;
  const BdfDeck::Card& card_;
  int index_;
  std::vector<Field>& fields_;
  Id id_ = 0;
  bool has_id_ = false;
};

// ------------------------------------------------------------------------------------------
// Card classes FTB knows but does not read.
// ------------------------------------------------------------------------------------------

/// Cards with structural meaning FTB cannot represent: reading on would silently change the
/// part, so they are errors. Returns the reason, or nullptr.
const char* unsupportedStructure(const std::string& name) {
  static const std::unordered_map<std::string, const char*> table = [] {
    std::unordered_map<std::string, const char*> t;
    for (const char* n :
         {"CELAS1", "CELAS2", "CELAS3", "CELAS4", "CDAMP1", "CDAMP2", "CDAMP3", "CDAMP4", "CDAMP5",
          "CBUSH", "CBUSH1D", "CBUSH2D", "CVISC", "CGAP", "CFAST", "CWELD", "CSEAM"}) {
      t[n] = "spring, damper, bush and gap elements are not supported by FTB";
    }
    for (const char* n : {"CMASS1", "CMASS2", "CMASS3", "CMASS4", "CONM1"}) {
      t[n] = "FTB supports lumped masses as CONM2 only";
    }
    for (const char* n : {"CROD", "CONROD", "CTUBE", "CBEND", "CBEAM3"}) {
      t[n] = "rod, tube and curved beam elements are not supported; use CBAR or CBEAM";
    }
    for (const char* n : {"CPYRAM", "CSHEAR", "CTRIAX", "CTRIAX6", "CQUADX", "CTRAX3", "CTRAX6",
                          "CQUADX4", "CQUADX8", "CHEXCZ", "CPENTCZ", "CIFHEX", "CIFPENT"}) {
      t[n] = "this element type is not supported by FTB (solids: CTETRA, CHEXA, CPENTA)";
    }
    for (const char* n : {"RBAR", "RBAR1", "RBE1", "RROD", "RSPLINE", "RTRPLT", "RTRPLT1", "RJOINT",
                          "RSSCON", "RBE3D"}) {
      t[n] = "this rigid element is not supported; FTB reads RBE2 and RBE3";
    }
    t["MPC"] = "multipoint constraint equations (MPC) are not supported by FTB";
    t["GENEL"] = "general elements (GENEL) are not supported by FTB";
    return t;
  }();
  const auto it = table.find(name);
  return it == table.end() ? nullptr : it->second;
}

/// Surface elements a mesher writes for the boundary of a volume mesh: skipped unless their
/// property makes them real shells.
bool isSurfaceElement(const std::string& name) {
  return name == "CTRIA3" || name == "CTRIA6" || name == "CTRIAR" || name == "CQUAD4" ||
         name == "CQUAD8" || name == "CQUADR" || name == "CQUAD";
}

bool isForeignProperty(const std::string& name) {
  static const std::unordered_set<std::string> names = {
      "PSHELL",  "PCOMP", "PCOMPG", "PCOMPS",  "PSHEAR",  "PROD",    "PTUBE",  "PELAS",
      "PDAMP",   "PMASS", "PBUSH",  "PBUSH1D", "PGAP",    "PBEND",   "PBCOMP", "PBRSECT",
      "PBMSECT", "PVISC", "PWELD",  "PFAST",   "PLSOLID", "PLPLANE", "PSHLN1", "PSHLN2"};
  return names.count(name) != 0;
}

bool isForeignMaterial(const std::string& name) {
  static const std::unordered_set<std::string> names = {"MAT2",  "MAT3",  "MAT8",  "MAT9",  "MAT10",
                                                        "MAT11", "MATHE", "MATHP", "MATORT"};
  return names.count(name) != 0;
}

bool isForeignCoordinateSystem(const std::string& name) {
  return name == "CORD1R" || name == "CORD1C" || name == "CORD1S" || name == "CORD2C" ||
         name == "CORD2S" || name == "CORD3G" || name == "CORD3R";
}

/// Cards that are read by FTB; a misspelt name close to one of these gets a hint.
const std::vector<std::string>& supportedNames() {
  static const std::vector<std::string> names = {
      "GRID",  "GRDSET", "CORD2R", "CTETRA", "CHEXA", "CPENTA", "CBAR",   "CBEAM",
      "BAROR", "BEAMOR", "PSOLID", "PBAR",   "PBARL", "PBEAM",  "PBEAML", "MAT1",
      "CONM2", "RBE2",   "RBE3",   "SPC",    "SPC1",  "PARAM",  "INCLUDE"};
  return names;
}

/// Cards commonly found in bulk data that FTB has no use for (no "did you mean" for these).
bool isKnownIgnorable(const std::string& name) {
  static const std::unordered_set<std::string> names = {
      "EIGRL",   "EIGR",    "EIGB",    "EIGC",    "EIGP",    "FORCE",   "FORCE1",  "FORCE2",
      "MOMENT",  "MOMENT1", "MOMENT2", "PLOAD",   "PLOAD1",  "PLOAD2",  "PLOAD4",  "PLOADX1",
      "GRAV",    "ACCEL",   "ACCEL1",  "RFORCE",  "LOAD",    "SPCADD",  "SPCD",    "MPCADD",
      "TEMP",    "TEMPD",   "TEMPP1",  "DLOAD",   "TLOAD1",  "TLOAD2",  "RLOAD1",  "RLOAD2",
      "DAREA",   "DELAY",   "DPHASE",  "TABLED1", "TABLED2", "TABLED3", "TABLED4", "TABLEM1",
      "TABLEM2", "TABLEM3", "TABLEM4", "TABDMP1", "TSTEP",   "TSTEPNL", "NLPARM",  "FREQ",
      "FREQ1",   "FREQ2",   "FREQ3",   "FREQ4",   "FREQ5",   "ASET",    "ASET1",   "BSET",
      "BSET1",   "CSET",    "CSET1",   "QSET",    "QSET1",   "OMIT",    "OMIT1",   "SUPORT",
      "SUPORT1", "SESET",   "SEBSET",  "SEBSET1", "SECSET",  "SECSET1", "SEQSET",  "SEQSET1",
      "PLOTEL",  "SPOINT",  "EPOINT",  "MAT4",    "MAT5",    "MATS1",   "MATT1",   "MATT4",
      "MATT5",   "DTI",     "DMIG",    "DMI",     "DOPTPRM", "DESVAR",  "DRESP1",  "DRESP2",
      "DCONSTR", "DVPREL1", "DVPREL2", "DEQATN",  "DTABLE",  "SET1",    "SET3",    "BLSEG",
      "BCTSET",  "BSURF",   "BCPROP",  "BCTPARA", "CONV",    "CHBDYG",  "CHBDYE",  "CHBDYP",
      "PCONV",   "PHBDY",   "QBDY1",   "QHBDY",   "RADBC",   "TEMPBC",  "SPCOFF",  "SPCOFF1",
      "MONPNT1", "USET",    "USET1",   "CORD1R",  "CORD1C",  "CORD1S",  "CORD2C",  "CORD2S",
      "CORD3G",  "CORD3R",  "ECHOON",  "ECHOOFF", "SNORM",   "RFORCE1", "PRESAX",  "DEFORM"};
  return names.count(name) != 0;
}

// ------------------------------------------------------------------------------------------
// Staging: what must wait until all cards are read (bulk data is unsorted).
// ------------------------------------------------------------------------------------------

struct NodeRef {
  Id node;
  int field;
  const char* name;
};

/// A card whose node references are checked after all GRIDs are known.
struct NodeRefs {
  int card;
  std::vector<NodeRef> refs;
};

struct GridStage {
  Id id;
  Id cp;
  int card;
};

struct CordStage {
  Id rid = 0;
  Eigen::Vector3d a, b, c;
  int card = -1;
  bool resolved = false;
  bool visiting = false;
};

enum class OrientationKind { kNone, kVector, kNode };

/// Beam orientation as written: X1-X3 (in GA's displacement system or basic) or G0.
struct Orientation {
  OrientationKind kind = OrientationKind::kNone;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Id g0 = 0;
  bool basic = false;  ///< OFFT's first letter B: v in basic instead of GA's CD system
  int card = -1;       ///< where it was written (the element, or BAROR/BEAMOR)
};

struct BeamStage {
  Id eid;
  int card;
  Orientation orientation;
};

/// BAROR / BEAMOR defaults.
struct BeamDefaults {
  int card = -1;
  Id pid = 0;
  Orientation orientation;  ///< its `basic` is the default OFFT of the beams
};

struct MassStage {
  std::size_t index;
  int card;
  std::int64_t cid;
  Eigen::Vector3d x;
  Eigen::Matrix3d inertia;
};

struct SurfaceElement {
  Id eid;
  Id pid;
  int card;
};

struct SpcRange {
  int card;
  Id sid;
  int components;
  Id first, last;
};

/// An entity of a kind FTB does not read (a PSHELL, a MAT9, a CORD2C), remembered so that a
/// reference to it gets a precise message.
struct Foreign {
  std::string card;
  int card_index;
};

// ------------------------------------------------------------------------------------------
// The reader.
// ------------------------------------------------------------------------------------------
class Reader {
 public:
  Reader(const BdfDeck& deck, const BdfReadOptions& options, std::vector<std::string>* warnings)
      : deck_(deck), options_(options), warnings_out_(warnings) {}

  FeModel read() {
    model_.source_file = deck_.topFile();
    const auto& cards = deck_.cards();
    // Defaults that apply to other cards are read first, wherever they are in the file.
    for (std::size_t c = 0; c < cards.size(); ++c) {
      const std::string& n = cards[c].name;
      if (n == "GRDSET" || n == "BAROR" || n == "BEAMOR") {
        CardReader r(deck_, static_cast<int>(c), fields_);
        if (n == "GRDSET") {
          readGrdset(r);
        } else {
          readBeamDefaults(r, n == "BAROR" ? baror_ : beamor_);
        }
      }
    }
    for (std::size_t c = 0; c < cards.size(); ++c) {
      CardReader r(deck_, static_cast<int>(c), fields_);
      dispatch(r);
    }
    finish();
    return std::move(model_);
  }

 private:
  // ---- dispatch --------------------------------------------------------------------------
  void dispatch(CardReader& r) {
    const std::string& n = r.name();
    if (n == "GRID") return readGrid(r);
    if (n == "CTETRA") return readSolid(r, 4, 10);
    if (n == "CHEXA") return readSolid(r, 8, 20);
    if (n == "CPENTA") return readSolid(r, 6, 15);
    if (n == "CORD2R") return readCord2r(r);
    if (n == "CBAR" || n == "CBEAM") return readBeam(r);
    if (n == "PSOLID") return readPsolid(r);
    if (n == "PBAR") return readPbar(r);
    if (n == "PBARL" || n == "PBEAML") return readBeamLibrary(r);
    if (n == "PBEAM") return readPbeam(r);
    if (n == "MAT1") return readMat1(r);
    if (n == "CONM2") return readConm2(r);
    if (n == "RBE2") return readRbe2(r);
    if (n == "RBE3") return readRbe3(r);
    if (n == "SPC") return readSpc(r);
    if (n == "SPC1") return readSpc1(r);
    if (n == "PARAM") return readParam(r);
    if (n == "GRDSET" || n == "BAROR" || n == "BEAMOR") return;  // read first, see read()
    if (const char* why = unsupportedStructure(n)) {
      if (r.value(1).type == BdfFieldType::kInteger) r.setId(r.value(1).integer);
      r.failCard(why, "remove the " + n + " entries or replace them by supported ones");
    }
    if (isSurfaceElement(n)) {
      const Id eid = r.id(1, "EID");
      r.setId(eid);
      surfaces_[n].push_back({eid, r.idOr(2, "PID", eid), r.cardIndex()});
      return;
    }
    if (isForeignProperty(n)) return rememberForeign(r, foreign_properties_, "PID");
    if (isForeignMaterial(n)) return rememberForeign(r, foreign_materials_, "MID");
    if (isForeignCoordinateSystem(n)) {
      rememberForeign(r, foreign_systems_, "CID");
      if (n.rfind("CORD1", 0) == 0 && !r.blank(5)) {  // CORD1x define two systems per card
        const Id second = r.id(5, "CIDB");
        foreign_systems_.emplace(second, Foreign{n, r.cardIndex()});
      }
      return;
    }
    ++model_.ignored_cards[n];
  }

  void rememberForeign(CardReader& r, std::map<Id, Foreign>& table, const char* id_name) {
    const Id id = r.id(1, id_name);
    r.setId(id);
    if (&table == &foreign_systems_ && cords_.count(id) != 0) {
      r.fail(1, id_name,
             "coordinate system " + str(id) + " is already defined by a CORD2R at " +
                 cardLocation(cords_.at(id).card).str());
    }
    table.emplace(id, Foreign{r.name(), r.cardIndex()});
    if (&table == &foreign_properties_) checkNewProperty(r, id);
    ++model_.ignored_cards[r.name()];
  }

  // ---- grid points and coordinate systems ------------------------------------------------
  void readGrdset(CardReader& r) {
    if (grdset_card_ >= 0) r.failCard("only one GRDSET entry is allowed");
    grdset_card_ = r.cardIndex();
    r.blankFields(1, 1);
    grdset_cp_ = r.systemOr(2, "CP");
    r.blankFields(3, 5);
    grdset_cd_ = r.systemOr(6, "CD");
    grdset_ps_ = r.componentsOr(7, "PS", 0);
    r.integerOr(8, "SEID", 0);
    r.endsAt(8);
  }

  void readGrid(CardReader& r) {
    const Id id = r.id(1, "ID");
    r.setId(id);
    Node node;
    node.id = id;
    const Id cp = r.blank(2) ? grdset_cp_ : r.systemOr(2, "CP");
    node.x_basic = {r.realOr(3, "X1", 0.0), r.realOr(4, "X2", 0.0), r.realOr(5, "X3", 0.0)};
    node.cd = r.blank(6) ? grdset_cd_ : r.integerOr(6, "CD", 0);
    if (node.cd < 0) {
      r.fail(6, "CD", "CD " + str(node.cd) + " (fluid grid points) is not supported");
    }
    node.permanent_spc = r.blank(7) ? grdset_ps_ : r.components(7, "PS");
    r.integerOr(8, "SEID", 0);  // superelement id: FTB reads one part per file
    r.endsAt(8);
    node.where = r.where();
    const std::size_t before = model_.nodes.size();
    auto it = model_.nodes.try_emplace(model_.nodes.end(), id);
    if (model_.nodes.size() == before) {
      r.fail(1, "ID", "grid point " + str(id) + " is already defined at " + it->second.where.str());
    }
    it->second = std::move(node);
    if (cp != 0 || it->second.cd != 0) grids_.push_back({id, cp, r.cardIndex()});
  }

  void readCord2r(CardReader& r) {
    const Id cid = r.id(1, "CID");
    r.setId(cid);
    CordStage s;
    s.rid = r.systemOr(2, "RID");
    s.a = {r.realOr(3, "A1", 0.0), r.realOr(4, "A2", 0.0), r.realOr(5, "A3", 0.0)};
    s.b = {r.realOr(6, "B1", 0.0), r.realOr(7, "B2", 0.0), r.realOr(8, "B3", 0.0)};
    s.c = {r.realOr(9, "C1", 0.0), r.realOr(10, "C2", 0.0), r.realOr(11, "C3", 0.0)};
    r.endsAt(11);
    if (s.rid == cid) r.fail(2, "RID", "a coordinate system cannot be defined in itself");
    s.card = r.cardIndex();
    if (const auto it = cords_.find(cid); it != cords_.end()) {
      r.fail(1, "CID",
             "coordinate system " + str(cid) + " is already defined at " +
                 cardLocation(it->second.card).str());
    }
    if (const auto it = foreign_systems_.find(cid); it != foreign_systems_.end()) {
      r.fail(1, "CID",
             "coordinate system " + str(cid) + " is already defined by a " + it->second.card +
                 " at " + cardLocation(it->second.card_index).str());
    }
    cords_.emplace(cid, s);
  }

  // ---- elements --------------------------------------------------------------------------
  /// Elements, CONM2, RBE2 and RBE3 share one id namespace (as in Nastran).
  void checkNewElementId(CardReader& r, Id eid) {
    if (const auto it = model_.elements.find(eid); it != model_.elements.end()) {
      r.fail(1, "EID",
             "element id " + str(eid) + " is already used by " + it->second.card + " " + str(eid) +
                 " at " + it->second.where.str());
    }
    if (const auto it = other_element_ids_.find(eid); it != other_element_ids_.end()) {
      r.fail(1, "EID",
             "element id " + str(eid) + " is already used by " +
                 deck_.cards()[static_cast<std::size_t>(it->second)].name + " " + str(eid) +
                 " at " + cardLocation(it->second).str());
    }
  }

  Element& newElement(CardReader& r, Id eid) {
    if (!other_element_ids_.empty()) checkNewElementId(r, eid);
    const std::size_t before = model_.elements.size();
    auto it = model_.elements.try_emplace(model_.elements.end(), eid);
    if (model_.elements.size() == before) checkNewElementId(r, eid);
    element_cards_.push_back({eid, r.cardIndex(), &it->second});
    Element& e = it->second;
    e.id = eid;
    e.card = r.name();
    e.where = r.where();
    return e;
  }

  void readSolid(CardReader& r, int corners, int all) {
    const Id eid = r.id(1, "EID");
    r.setId(eid);
    const Id pid = r.idOr(2, "PID", eid);  // Nastran: PID defaults to EID
    Id nodes[20];
    int midside = 0;
    for (int j = 0; j < all; ++j) {
      const int k = 3 + j;
      if (j < corners) {
        nodes[j] = r.id(k, kSolidNodeNames[j]);
      } else {
        // Midside nodes may be blank or 0 (absent); FTB needs all of them or none.
        const std::int64_t g = r.integerOr(k, kSolidNodeNames[j], 0);
        if (g < 0)
          r.fail(k, kSolidNodeNames[j], "expected a positive id, found " + std::to_string(g));
        nodes[j] = g;
        if (g != 0) ++midside;
      }
    }
    r.endsAt(2 + all);
    if (midside != 0 && midside != all - corners) {
      r.failCard(
          std::to_string(midside) + " of " + std::to_string(all - corners) + " midside nodes given",
          r.name() + " elements need all midside nodes or none (" + std::to_string(corners) +
              " or " + std::to_string(all) + " nodes)");
    }
    const int count = midside != 0 ? all : corners;
    for (int j = 1; j < count; ++j) {
      for (int i = 0; i < j; ++i) {
        if (nodes[i] == nodes[j]) {
          r.fail(3 + j, kSolidNodeNames[j],
                 "node " + str(nodes[j]) + " appears twice (also as " + kSolidNodeNames[i] + ")");
        }
      }
    }
    Element& e = newElement(r, eid);
    e.pid = pid;
    e.nodes.assign(nodes, nodes + count);
    const bool quadratic = midside != 0;
    if (corners == 4) e.type = quadratic ? ElementType::kTet10 : ElementType::kTet4;
    if (corners == 8) e.type = quadratic ? ElementType::kHex20 : ElementType::kHex8;
    if (corners == 6) e.type = quadratic ? ElementType::kPenta15 : ElementType::kPenta6;
  }

  /// Orientation fields X1/G0 (k), X2, X3 of CBAR, CBEAM, BAROR, BEAMOR.
  Orientation readOrientation(CardReader& r, int k) {
    Orientation o;
    o.card = r.cardIndex();
    const BdfField f = r.value(k);
    if (f.type == BdfFieldType::kInteger) {
      if (!r.blank(k + 1) || !r.blank(k + 2)) {
        r.fail(k + 1, "X2",
               "must be blank when field " + std::to_string(k) + " holds the orientation node G0");
      }
      o.kind = OrientationKind::kNode;
      o.g0 = r.id(k, "G0");
    } else if (f.type != BdfFieldType::kBlank || !r.blank(k + 1) || !r.blank(k + 2)) {
      o.kind = OrientationKind::kVector;
      o.v = {r.realOr(k, "X1", 0.0), r.realOr(k + 1, "X2", 0.0), r.realOr(k + 2, "X3", 0.0)};
    }
    return o;
  }

  /// OFFT (field 8): only its first letter matters without offsets (G: v in GA's CD system,
  /// B: v in basic). Blank returns `fallback`.
  bool readOfft(CardReader& r, bool fallback) {
    if (r.name() == "CBEAM" || r.name() == "BEAMOR") {
      // CBEAM field 8 is OFFT or BIT (a real, for p-elements; then OFFT is the default GGG).
      const BdfField f = r.value(8);
      if (f.type == BdfFieldType::kReal || f.type == BdfFieldType::kInteger) return false;
    }
    const std::string offt = r.word(8, "OFFT");
    if (offt.empty()) return fallback;
    static const char* kValid[] = {"GGG", "BGG", "GGO", "BGO", "GOG", "BOG", "GOO", "BOO"};
    if (std::find(std::begin(kValid), std::end(kValid), offt) == std::end(kValid)) {
      r.fail(8, "OFFT", "'" + bdfPrintable(offt) + "' is not an offset type",
             "use GGG, BGG, GGO, BGO, GOG, BOG, GOO or BOO");
    }
    return offt[0] == 'B';
  }

  void readBeamDefaults(CardReader& r, BeamDefaults& d) {
    if (d.card >= 0) r.failCard("only one " + r.name() + " entry is allowed");
    d.card = r.cardIndex();
    r.blankFields(1, 1);
    d.pid = r.idOr(2, "PID", 0);
    r.blankFields(3, 4);
    d.orientation = readOrientation(r, 5);
    d.orientation.basic = readOfft(r, false);
    r.endsAt(8);
  }

  void readBeam(CardReader& r) {
    const bool cbeam = r.name() == "CBEAM";
    const BeamDefaults& defaults = cbeam ? beamor_ : baror_;
    const Id eid = r.id(1, "EID");
    r.setId(eid);
    const Id pid = r.idOr(2, "PID", defaults.pid != 0 ? defaults.pid : eid);
    const Id ga = r.id(3, "GA");
    const Id gb = r.id(4, "GB");
    if (ga == gb) r.fail(4, "GB", "GB equals GA (" + str(ga) + ")");
    Orientation o = readOrientation(r, 5);
    if (o.kind == OrientationKind::kNone) o = defaults.orientation;
    if (o.kind == OrientationKind::kNone) {
      r.fail(5, "X1/G0", "the orientation vector is missing",
             "give X1, X2, X3 or an orientation node G0 (or a " +
                 std::string(cbeam ? "BEAMOR" : "BAROR") + " entry)");
    }
    o.basic = readOfft(r, defaults.orientation.basic);
    static const char* kPinNames[2] = {"PA", "PB"};
    for (int k = 9; k <= 10; ++k) {
      if (!r.blank(k) && r.integerOr(k, kPinNames[k - 9], 0) != 0) {
        r.fail(k, kPinNames[k - 9], "pin flags (end releases) are not supported by FTB");
      }
    }
    static const char* kOffsetNames[6] = {"W1A", "W2A", "W3A", "W1B", "W2B", "W3B"};
    for (int k = 11; k <= 16; ++k) {
      if (r.realOr(k, kOffsetNames[k - 11], 0.0) != 0.0) {
        r.fail(k, kOffsetNames[k - 11], "beam end offsets are not supported by FTB",
               "move GA/GB to the beam axis, or connect the offset end with an RBE2");
      }
    }
    if (cbeam) {
      for (int k = 17; k <= 18; ++k) {
        if (r.integerOr(k, k == 17 ? "SA" : "SB", 0) != 0) {
          r.fail(k, k == 17 ? "SA" : "SB", "warping scalar points are not supported by FTB");
        }
      }
    }
    r.endsAt(cbeam ? 18 : 16);
    Element& e = newElement(r, eid);
    e.type = ElementType::kBeam;
    e.pid = pid;
    e.nodes = {ga, gb};
    beams_.push_back({eid, r.cardIndex(), o});
  }

  // ---- properties and materials -----------------------------------------------------------
  void checkNewProperty(CardReader& r, Id pid) {
    if (const auto it = model_.properties.find(pid); it != model_.properties.end()) {
      r.fail(1, "PID",
             "property " + str(pid) + " is already defined by " + it->second.card + " at " +
                 it->second.where.str());
    }
    // Foreign properties are entered before this check when the new card is one of them.
    const auto it = foreign_properties_.find(pid);
    if (it != foreign_properties_.end() && it->second.card_index != r.cardIndex()) {
      r.fail(1, "PID",
             "property " + str(pid) + " is already defined by " + it->second.card + " at " +
                 cardLocation(it->second.card_index).str());
    }
  }

  /// Enter `p` (beams: its section constants already set) as property `pid` of card `r`.
  void newProperty(CardReader& r, Id pid, Property::Kind kind, Id mid, Property p = {}) {
    checkNewProperty(r, pid);
    property_cards_[pid] = r.cardIndex();
    p.id = pid;
    p.kind = kind;
    p.mid = mid;
    p.card = r.name();
    p.where = r.where();
    model_.properties.emplace(pid, std::move(p));
  }

  void readPsolid(CardReader& r) {
    const Id pid = r.id(1, "PID");
    r.setId(pid);
    const Id mid = r.id(2, "MID");
    r.integerOr(3, "CORDM", 0);  // material axes: irrelevant for isotropic MAT1
    const std::string fctn = r.word(7, "FCTN");
    if (!fctn.empty() && fctn != "SMECH") {
      r.fail(7, "FCTN", "'" + bdfPrintable(fctn) + "' solids (fluids) are not supported by FTB",
             "leave FCTN blank or write SMECH");
    }
    r.endsAt(7);
    newProperty(r, pid, Property::Kind::kSolid, mid);
  }

  /// A, I1, I2, I12, J checks common to PBAR and PBEAM (fields give the messages' locations).
  void checkSectionConstants(CardReader& r, const Property& p, int k_i1, int k_i12) {
    if (p.I1 * p.I2 <= p.I12 * p.I12 && (p.I1 != 0.0 || p.I2 != 0.0 || p.I12 != 0.0)) {
      r.fail(p.I12 != 0.0 ? k_i12 : k_i1, p.I12 != 0.0 ? "I12" : "I1",
             "the area moments violate I1 * I2 > I12^2");
    }
  }

  void readPbar(CardReader& r) {
    const Id pid = r.id(1, "PID");
    r.setId(pid);
    const Id mid = r.id(2, "MID");
    Property p;
    p.A = r.nonNegative(3, "A");
    p.I1 = r.nonNegative(4, "I1");
    p.I2 = r.nonNegative(5, "I2");
    p.J = r.nonNegative(6, "J");
    p.nsm = r.realOr(7, "NSM", 0.0);
    r.blankFields(8, 8);
    for (int k = 9; k <= 16; ++k)
      r.realOr(k, kStressPointNames[k - 9], 0.0);
    // Blank K1/K2 mean no shear flexibility in Nastran, which is FTB's K = 0.
    p.K1 = r.nonNegative(17, "K1");
    p.K2 = r.nonNegative(18, "K2");
    p.I12 = r.realOr(19, "I12", 0.0);
    r.endsAt(19);
    checkSectionConstants(r, p, 4, 19);
    newProperty(r, pid, Property::Kind::kBeam, mid, std::move(p));
  }

  /// Reads `n` DIMi starting at field k into dim; all must be positive.
  void readDimensions(CardReader& r, int k, int n, double* dim, const char* suffix) {
    for (int i = 0; i < n; ++i) {
      const std::string name = "DIM" + std::to_string(i + 1) + suffix;
      if (r.blank(k + i)) {
        r.fail(k + i, name.c_str(), "the section needs " + std::to_string(n) + " dimensions");
      }
      dim[i] = r.real(k + i, name.c_str());
      if (!(dim[i] > 0.0)) r.fail(k + i, name.c_str(), "dimensions must be positive");
    }
  }

  void readBeamLibrary(CardReader& r) {
    const bool pbeaml = r.name() == "PBEAML";
    const Id pid = r.id(1, "PID");
    r.setId(pid);
    const Id mid = r.id(2, "MID");
    const std::string group = r.word(3, "GROUP");
    if (!group.empty() && group != "MSCBML0") {
      r.fail(3, "GROUP", "beam library '" + bdfPrintable(group) + "' is not supported",
             "leave GROUP blank (the standard library MSCBML0)");
    }
    const std::string type = r.word(4, "TYPE");
    if (type.empty()) r.fail(4, "TYPE", "the cross-section type is missing");
    const std::optional<BeamShape> shape = beamShapeFromName(type);
    if (!shape) {
      r.fail(4, "TYPE", "cross-section type '" + bdfPrintable(type) + "' is not supported",
             std::string("FTB computes ") + beamShapeNames() +
                 "; give other sections as PBAR/PBEAM constants");
    }
    const int n = beamShapeDimensionCount(*shape);
    r.blankFields(5, 8, "the dimensions DIM1, DIM2, ... start on the continuation line (field 9)");
    double dim[6];
    readDimensions(r, 9, n, dim, pbeaml ? "(A)" : "");
    if (const std::string problem = beamShapeProblem(*shape, dim); !problem.empty()) {
      r.fail(9, "DIM1", problem);
    }
    Property p;
    const BeamSection s = beamSection(*shape, dim);
    p.A = s.A;
    p.I1 = s.I1;
    p.I2 = s.I2;
    p.I12 = s.I12;
    p.J = s.J;
    p.K1 = s.K1;
    p.K2 = s.K2;
    p.nsm = r.realOr(9 + n, pbeaml ? "NSM(A)" : "NSM", 0.0);
    if (!(std::isfinite(p.A) && std::isfinite(p.I1) && std::isfinite(p.I2) && std::isfinite(p.J) &&
          std::isfinite(p.K1) && std::isfinite(p.K2))) {
      r.fail(9, "DIM1", "the section constants overflow for these dimensions");
    }
    int last = 9 + n;
    if (pbeaml) {
      // Further stations: SO, X/XB, DIM1..DIMn, NSM each. FTB uses end A (with a warning when
      // the beam tapers).
      bool tapered = false;
      for (int k = last + 1; k <= r.size(); k += n + 3) {
        const std::string so = r.word(k, "SO");
        if (so.empty() && r.blank(k + 1)) break;
        if (so != "YES" && so != "NO") r.fail(k, "SO", "expected YES or NO");
        const double x = r.real(k + 1, "X/XB");
        if (!(x > 0.0 && x <= 1.0)) r.fail(k + 1, "X/XB", "must be in (0, 1]");
        double station[6];
        readDimensions(r, k + 2, n, station, "");
        for (int i = 0; i < n; ++i)
          tapered = tapered || station[i] != dim[i];
        last = k + n + 2;
        r.realOr(last, "NSM", 0.0);
      }
      if (tapered) warnTapered(r);
    }
    r.endsAt(last);
    newProperty(r, pid, Property::Kind::kBeam, mid, std::move(p));
  }

  void warnTapered(CardReader& r) {
    warn(r.where().str() + ": " + r.subject() +
         ": tapered beam; FTB uses the end A section along the whole element");
  }

  void readPbeam(CardReader& r) {
    const Id pid = r.id(1, "PID");
    r.setId(pid);
    const Id mid = r.id(2, "MID");
    Property p;
    p.A = r.nonNegative(3, "A(A)");
    p.I1 = r.nonNegative(4, "I1(A)");
    p.I2 = r.nonNegative(5, "I2(A)");
    p.I12 = r.realOr(6, "I12(A)", 0.0);
    p.J = r.nonNegative(7, "J(A)");
    p.nsm = r.realOr(8, "NSM(A)", 0.0);
    checkSectionConstants(r, p, 4, 6);
    // Line 2 holds the stress recovery points at end A unless it starts a station (SO is a
    // word); stations are SO, X/XB, A, I1, I2, I12, J, NSM (+ a stress point line for YES);
    // then K1, K2, S1, S2, NSI(A), NSI(B), CW(A), CW(B) and M1(A) .. N2(B) follow.
    const auto stress_points = [&](int first) {
      for (int i = 0; i < 8; ++i)
        r.realOr(first + i, kStressPointNames[i], 0.0);
    };
    int k = 9;
    if (r.value(9).type != BdfFieldType::kCharacter) {
      stress_points(9);
      k = 17;
    }
    bool tapered = false;
    double last_x = 0.0;
    while (r.value(k).type == BdfFieldType::kCharacter) {
      const std::string so = r.word(k, "SO");
      if (so != "YES" && so != "YESA" && so != "NO") r.fail(k, "SO", "expected YES, YESA or NO");
      const double x = r.real(k + 1, "X/XB");
      if (!(x > last_x && x <= 1.0)) {
        r.fail(k + 1, "X/XB", "stations must increase within (0, 1]");
      }
      last_x = x;
      const double a_end[6] = {p.A, p.I1, p.I2, p.I12, p.J, p.nsm};
      static const char* kNames[6] = {"A", "I1", "I2", "I12", "J", "NSM"};
      for (int i = 0; i < 6; ++i) {
        // Blank values at a station take end A's (exact for end B, Nastran interpolates
        // intermediate ones, which is the same for an untapered beam).
        const double v = r.realOr(k + 2 + i, kNames[i], a_end[i]);
        tapered = tapered || v != a_end[i];
      }
      if (so == "YES") stress_points(k + 8);
      k += so == "YES" ? 16 : 8;
    }
    if (tapered) warnTapered(r);
    p.K1 = r.nonNegative(k, "K1", 1.0);  // PBEAM's defaults: K = 1 (blank is not 0 here)
    p.K2 = r.nonNegative(k + 1, "K2", 1.0);
    static const char* kTail[14] = {"S1",    "S2",    "NSI(A)", "NSI(B)", "CW(A)",
                                    "CW(B)", "M1(A)", "M2(A)",  "M1(B)",  "M2(B)",
                                    "N1(A)", "N2(A)", "N1(B)",  "N2(B)"};
    bool ignored_terms = false;
    for (int i = 0; i < 14; ++i) {
      const int field = k + 2 + i;
      const double v = r.realOr(field, kTail[i], 0.0);
      if (v == 0.0) continue;
      if (i >= 6) {
        r.fail(field, kTail[i],
               "offsets of the non-structural mass or the neutral axis are not supported by FTB");
      }
      ignored_terms = true;
    }
    if (ignored_terms) {
      warn(r.where().str() + ": " + r.subject() +
           ": taper shear relief (S1, S2), non-structural mass inertia (NSI) and warping (CW) "
           "are not modelled by FTB and are ignored");
    }
    r.endsAt(k + 15);
    newProperty(r, pid, Property::Kind::kBeam, mid, std::move(p));
  }

  void readMat1(CardReader& r) {
    const Id mid = r.id(1, "MID");
    r.setId(mid);
    const std::optional<double> e = r.realOpt(2, "E");
    const std::optional<double> g = r.realOpt(3, "G");
    const std::optional<double> nu = r.realOpt(4, "NU");
    Material m;
    m.id = mid;
    m.rho = r.nonNegative(5, "RHO");
    r.realOr(6, "A", 0.0);
    r.realOr(7, "TREF", 0.0);
    r.realOr(8, "GE", 0.0);
    r.realOr(9, "ST", 0.0);
    r.realOr(10, "SC", 0.0);
    r.realOr(11, "SS", 0.0);
    r.integerOr(12, "MCSID", 0);
    r.endsAt(12);
    if (e && *e < 0.0) r.fail(2, "E", "must not be negative");
    if (g && *g < 0.0) r.fail(3, "G", "must not be negative");
    if (nu && !(*nu > -1.0 && *nu <= 0.5)) r.fail(4, "NU", "must satisfy -1 < NU <= 0.5");
    // Nastran's MAT1 rules (QRG, MAT1 remarks): E and G may not both be blank; one blank of
    // E, G, NU follows from E = 2 (1 + NU) G; E alone gives G = NU = 0, G alone E = NU = 0.
    if (!e && !g) r.fail(2, "E", "E and G are both blank", "give two of E, G and NU");
    if (e && g && nu) {
      m.E = *e;
      m.G = *g;
      m.nu = *nu;
      if (m.G > 0.0 && std::abs(1.0 - m.E / (2.0 * (1.0 + m.nu) * m.G)) > 0.01) {
        warn(r.where().str() + ": " + r.subject() +
             ": E, G and NU are inconsistent by more than 1 % (E = 2 (1 + NU) G); they are used "
             "as given");
      }
    } else if (e && g) {
      m.E = *e;
      m.G = *g;
      if (!(m.G > 0.0)) r.fail(3, "G", "G must be positive to compute NU = E / (2 G) - 1");
      m.nu = m.E / (2.0 * m.G) - 1.0;
      if (!(m.nu > -1.0 && m.nu <= 0.5)) {
        r.fail(3, "G", "E and G give NU = " + std::to_string(m.nu) + ", outside (-1, 0.5]");
      }
    } else if (e && nu) {
      m.E = *e;
      m.nu = *nu;
      m.G = m.E / (2.0 * (1.0 + m.nu));
    } else if (g && nu) {
      m.G = *g;
      m.nu = *nu;
      m.E = 2.0 * (1.0 + m.nu) * m.G;
    } else if (e) {
      m.E = *e;
    } else {
      m.G = *g;
    }
    if (!(std::isfinite(m.E) && std::isfinite(m.G))) {
      r.failCard("E, G and NU overflow");
    }
    m.where = r.where();
    if (const auto it = model_.materials.find(mid); it != model_.materials.end()) {
      r.fail(1, "MID", "material " + str(mid) + " is already defined at " + it->second.where.str());
    }
    model_.materials.emplace(mid, m);
  }

  // ---- masses, rigid elements, constraints -------------------------------------------------
  void newOtherElementId(CardReader& r, Id eid) {
    checkNewElementId(r, eid);
    other_element_ids_.emplace(eid, r.cardIndex());
  }

  void readConm2(CardReader& r) {
    const Id eid = r.id(1, "EID");
    r.setId(eid);
    ConcentratedMass m;
    m.id = eid;
    m.node = r.id(2, "G");
    const std::int64_t cid = r.integerOr(3, "CID", 0);
    if (cid < -1) r.fail(3, "CID", "expected -1, 0 or a coordinate system id");
    m.mass = r.nonNegative(4, "M");
    const Eigen::Vector3d x{r.realOr(5, "X1", 0.0), r.realOr(6, "X2", 0.0), r.realOr(7, "X3", 0.0)};
    r.blankFields(8, 8);
    const double i11 = r.nonNegative(9, "I11");
    const double i21 = r.realOr(10, "I21", 0.0);
    const double i22 = r.nonNegative(11, "I22");
    const double i31 = r.realOr(12, "I31", 0.0);
    const double i32 = r.realOr(13, "I32", 0.0);
    const double i33 = r.nonNegative(14, "I33");
    r.endsAt(14);
    // Nastran's CONM2 inertia matrix has the products of inertia with a minus sign.
    Eigen::Matrix3d inertia;
    inertia << i11, -i21, -i31, -i21, i22, -i32, -i31, -i32, i33;
    if (!inertiaIsPositive(inertia)) {
      r.fail(9, "I11", "the inertia tensor is not positive semi-definite",
             "the off-diagonal fields are products of inertia entered as Nastran defines them "
             "(the matrix holds -I21, -I31, -I32)");
    }
    m.where = r.where();
    newOtherElementId(r, eid);
    masses_.push_back({model_.masses.size(), r.cardIndex(), cid, x, inertia});
    model_.masses.push_back(m);
    node_refs_.push_back({r.cardIndex(), {{m.node, 2, "G"}}});
  }

  /// Sylvester's criterion for semi-definiteness (all principal minors >= 0, to rounding).
  static bool inertiaIsPositive(const Eigen::Matrix3d& I) {
    const double scale = std::max({I(0, 0), I(1, 1), I(2, 2), 0.0});
    const double tol = 1e-12 * scale;
    if (!I.allFinite()) return false;
    for (int i = 0; i < 3; ++i) {
      if (I(i, i) < -tol) return false;
    }
    for (int i = 0; i < 3; ++i) {
      for (int j = i + 1; j < 3; ++j) {
        if (I(i, i) * I(j, j) - I(i, j) * I(i, j) < -tol * scale) return false;
      }
    }
    return I.determinant() >= -tol * scale * scale;
  }

  void readRbe2(CardReader& r) {
    const Id eid = r.id(1, "EID");
    r.setId(eid);
    Rbe2 rbe;
    rbe.id = eid;
    rbe.independent_node = r.id(2, "GN");
    rbe.components = r.components(3, "CM");
    NodeRefs refs{r.cardIndex(), {{rbe.independent_node, 2, "GN"}}};
    int k = 4;
    for (; k <= r.size(); ++k) {
      const BdfField f = r.value(k);
      if (f.type == BdfFieldType::kBlank) continue;
      if (f.type == BdfFieldType::kReal) break;  // ALPHA (and TREF) close the list
      const Id g = r.id(k, "GM");
      if (g == rbe.independent_node) {
        r.fail(k, "GM", "grid point " + str(g) + " is the independent grid point GN");
      }
      rbe.dependent_nodes.push_back(g);
      refs.refs.push_back({g, k, "GM"});
    }
    if (k <= r.size()) {
      r.real(k, "ALPHA");
      r.realOr(k + 1, "TREF", 0.0);
      r.endsAt(k + 1);
    }
    if (rbe.dependent_nodes.empty()) r.fail(4, "GM1", "no dependent grid points given");
    rbe.where = r.where();
    newOtherElementId(r, eid);
    model_.rbe2s.push_back(std::move(rbe));
    node_refs_.push_back(std::move(refs));
  }

  void readRbe3(CardReader& r) {
    const Id eid = r.id(1, "EID");
    r.setId(eid);
    Rbe3 rbe;
    rbe.id = eid;
    r.blankFields(2, 2);
    rbe.ref_node = r.id(3, "REFGRID");
    rbe.ref_components = r.components(4, "REFC");
    NodeRefs refs{r.cardIndex(), {{rbe.ref_node, 3, "REFGRID"}}};
    int k = 5;
    while (k <= r.size()) {
      const BdfField f = r.value(k);
      if (f.type == BdfFieldType::kBlank) {
        ++k;
        continue;
      }
      if (f.type == BdfFieldType::kCharacter) {
        const std::string w = r.word(k, "");
        if (w == "UM") {
          r.fail(k, "UM", "the UM part of RBE3 (user-chosen dependent DOFs) is not supported",
                 "remove it; FTB makes REFGRID's REFC components dependent");
        }
        if (w == "ALPHA" || w == "TREF") {
          r.real(k + 1, w.c_str());
          k += 2;
          continue;
        }
        r.fail(k, "WT", "expected a weight, UM, ALPHA or TREF, found '" + bdfPrintable(w) + "'");
      }
      if (f.type == BdfFieldType::kInteger) {
        r.fail(k, "WT", "expected a real weight, found the integer " + std::string(r.text(k)),
               "weights need a decimal point (e.g. 1.0)");
      }
      Rbe3::Group group;
      group.weight = r.real(k, "WT");
      if (group.weight < 0.0) r.fail(k, "WT", "weights must not be negative");
      group.components = r.components(k + 1, "C");
      k += 2;
      for (; k <= r.size(); ++k) {
        const BdfField g = r.value(k);
        if (g.type == BdfFieldType::kBlank) continue;
        if (g.type != BdfFieldType::kInteger) break;
        const Id node = r.id(k, "G");
        group.nodes.push_back(node);
        refs.refs.push_back({node, k, "G"});
      }
      if (group.nodes.empty()) r.fail(k, "G", "a weight group needs at least one grid point");
      rbe.groups.push_back(std::move(group));
    }
    if (rbe.groups.empty()) r.fail(5, "WT1", "no weighted grid points given");
    bool any_weight = false;
    for (const auto& g : rbe.groups)
      any_weight = any_weight || g.weight > 0.0;
    if (!any_weight) r.fail(5, "WT1", "all weights are zero");
    rbe.where = r.where();
    newOtherElementId(r, eid);
    model_.rbe3s.push_back(std::move(rbe));
    node_refs_.push_back(std::move(refs));
  }

  void readSpc(CardReader& r) {
    const Id sid = r.id(1, "SID");
    r.setId(sid);
    static const char* kNames[2][3] = {{"G1", "C1", "D1"}, {"G2", "C2", "D2"}};
    NodeRefs refs{r.cardIndex(), {}};
    for (int pair = 0; pair < 2; ++pair) {
      const int k = 2 + 3 * pair;
      if (r.blank(k)) {
        if (!r.blank(k + 1) || !r.blank(k + 2)) r.fail(k, kNames[pair][0], "grid point missing");
        continue;
      }
      Spc spc;
      spc.sid = sid;
      spc.node = r.id(k, kNames[pair][0]);
      spc.components = r.components(k + 1, kNames[pair][1]);
      spc.value = r.realOr(k + 2, kNames[pair][2], 0.0);
      spc.where = r.where(k);
      model_.spcs.push_back(spc);
      refs.refs.push_back({spc.node, k, kNames[pair][0]});
    }
    r.endsAt(7);
    if (refs.refs.empty()) r.fail(2, "G1", "no grid point given");
    node_refs_.push_back(std::move(refs));
  }

  void readSpc1(CardReader& r) {
    const Id sid = r.id(1, "SID");
    r.setId(sid);
    const int c = r.components(2, "C");
    if (r.value(4).type == BdfFieldType::kCharacter && r.word(4, "") == "THRU") {
      const Id first = r.id(3, "G1");
      const Id last = r.id(5, "G2");
      if (last < first) r.fail(5, "G2", "THRU range ends before it starts");
      r.endsAt(5);
      ranges_.push_back({r.cardIndex(), sid, c, first, last});
      return;
    }
    NodeRefs refs{r.cardIndex(), {}};
    for (int k = 3; k <= r.size(); ++k) {
      if (r.blank(k)) continue;
      if (r.value(k).type == BdfFieldType::kCharacter) {
        r.fail(k, "G", "unexpected '" + bdfPrintable(r.text(k)) + "'",
               "THRU ranges are written as G1 THRU G2 in fields 3 to 5");
      }
      Spc spc;
      spc.sid = sid;
      spc.node = r.id(k, "G");
      spc.components = c;
      spc.where = r.where(k);
      model_.spcs.push_back(spc);
      refs.refs.push_back({spc.node, k, "G"});
    }
    if (refs.refs.empty()) r.fail(3, "G1", "no grid point given");
    node_refs_.push_back(std::move(refs));
  }

  void readParam(CardReader& r) {
    const std::string name = r.word(1, "N");
    if (name == "WTMASS") {
      const double v = r.real(2, "V1");
      if (!(v > 0.0)) r.fail(2, "V1", "WTMASS must be positive");
      if (wtmass_card_ >= 0 && v != wtmass_) {
        r.fail(2, "V1",
               "a different WTMASS is already given at " + cardLocation(wtmass_card_).str());
      }
      wtmass_ = v;
      wtmass_card_ = r.cardIndex();
      return;
    }
    ++model_.ignored_cards["PARAM"];
  }

  // ---- after all cards ---------------------------------------------------------------------
  SourceLocation cardLocation(int card) const {
    return deck_.location(deck_.cards()[static_cast<std::size_t>(card)].first_line);
  }

  /// A CardReader positioned on an earlier card, for messages about it. `id` is its id.
  CardReader reopen(int card, Id id) {
    CardReader r(deck_, card, reopen_fields_);
    r.setId(id);
    return r;
  }

  /// The resolved CORD2R `cid`, or an error at the referencing field that names what is wrong.
  const CoordinateSystem& system(Id cid, CardReader& r, int k, const char* name) {
    const auto it = model_.coordinate_systems.find(cid);
    if (it != model_.coordinate_systems.end()) return it->second;
    if (const auto f = foreign_systems_.find(cid); f != foreign_systems_.end()) {
      r.fail(k, name,
             "coordinate system " + str(cid) + " is a " + f->second.card +
                 "; FTB supports only CORD2R systems",
             "define it as an equivalent CORD2R");
    }
    r.fail(k, name, "coordinate system " + str(cid) + " is not defined");
  }

  void resolveCoordinateSystems() {
    for (auto& entry : cords_) {
      // Walk the RID chain up to the basic system or a resolved system, then resolve back.
      std::vector<Id> chain;
      Id cur = entry.first;
      while (true) {
        CordStage& s = cords_.at(cur);
        if (s.resolved) break;
        if (s.visiting) {
          std::string cycle;
          for (Id c : chain)
            cycle += str(c) + " -> ";
          cycle += str(cur);
          CardReader r = reopen(s.card, cur);
          r.fail(2, "RID", "coordinate systems " + cycle + " reference each other in a cycle");
        }
        s.visiting = true;
        chain.push_back(cur);
        if (s.rid == 0) break;
        if (cords_.find(s.rid) == cords_.end()) {
          CardReader r = reopen(s.card, cur);
          system(s.rid, r, 2, "RID");  // throws with the precise reason
        }
        cur = s.rid;
      }
      for (auto it = chain.rbegin(); it != chain.rend(); ++it)
        resolveSystem(*it);
    }
  }

  void resolveSystem(Id cid) {
    CordStage& s = cords_.at(cid);
    if (s.resolved) return;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    if (s.rid != 0) {
      const CoordinateSystem& parent = model_.coordinate_systems.at(s.rid);
      origin = parent.origin_basic;
      axes = parent.axes_basic;
    }
    const Eigen::Vector3d a = origin + axes * s.a;
    const Eigen::Vector3d b = origin + axes * s.b;
    const Eigen::Vector3d c = origin + axes * s.c;
    CardReader r = reopen(s.card, cid);
    if (!(allFinite(a) && allFinite(b) && allFinite(c))) {
      r.fail(3, "A1", "the points overflow in the basic system");
    }
    // z from A to B, x in the plane of A, B, C (QRG CORD2R): y = z × (C − A), x = y × z.
    const Eigen::Vector3d z = b - a;
    const double z_norm = z.norm();
    if (!(z_norm > 0.0) || !std::isfinite(z_norm)) {
      r.fail(6, "B1", "point B coincides with A, so the z axis is undefined");
    }
    const Eigen::Vector3d ac = c - a;
    const Eigen::Vector3d y = z.cross(ac);
    const double y_norm = y.norm();
    // Relative test: sin(angle between AB and AC) below 1e-10 means C is on the z axis.
    if (!(y_norm > 1e-10 * z_norm * ac.norm()) || !std::isfinite(y_norm)) {
      r.fail(9, "C1", "point C lies on the z axis (line AB), so the x-z plane is undefined");
    }
    CoordinateSystem cs;
    cs.id = cid;
    cs.origin_basic = a;
    cs.axes_basic.col(2) = z / z_norm;
    cs.axes_basic.col(1) = y / y_norm;
    cs.axes_basic.col(0) = cs.axes_basic.col(1).cross(cs.axes_basic.col(2));
    cs.where = r.where();
    model_.coordinate_systems[cid] = cs;
    s.resolved = true;
  }

  void resolveGrids() {
    for (const GridStage& g : grids_) {
      Node& node = model_.nodes.at(g.id);
      CardReader r = reopen(g.card, g.id);
      if (g.cp != 0) {
        const CoordinateSystem& cs = system(g.cp, r, r.blank(2) ? 0 : 2, "CP");
        node.x_basic = cs.origin_basic + cs.axes_basic * node.x_basic;
        if (!allFinite(node.x_basic)) r.fail(3, "X1", "the position overflows in the basic system");
      }
      if (node.cd != 0) {
        node.cd_axes = system(node.cd, r, r.blank(6) ? 0 : 6, "CD").axes_basic;
      }
    }
  }

  /// Index of node `id` in the sorted id list, or -1.
  std::ptrdiff_t nodeIndex(Id id) const {
    if (!dense_index_.empty()) {
      return id >= 0 && id < static_cast<Id>(dense_index_.size())
                 ? dense_index_[static_cast<std::size_t>(id)]
                 : -1;
    }
    const auto it = std::lower_bound(node_ids_.begin(), node_ids_.end(), id);
    return (it != node_ids_.end() && *it == id) ? it - node_ids_.begin() : -1;
  }

  /// The node `id`, marked as connected unless `mark` is false; an error at field k if absent.
  const Node& nodeOrFail(Id id, CardReader& r, int k, const char* name, bool mark = true) {
    const std::ptrdiff_t i = nodeIndex(id);
    if (i < 0) r.fail(k, name, "node " + str(id) + " is not defined");
    if (mark) used_[static_cast<std::size_t>(i)] = 1;
    return model_.nodes.find(id)->second;
  }

  const Property& propertyOrFail(const Element& e, CardReader& r, const char* expected) {
    const auto it = model_.properties.find(e.pid);
    const int k = r.blank(2) ? 0 : 2;
    if (it == model_.properties.end()) {
      if (const auto f = foreign_properties_.find(e.pid); f != foreign_properties_.end()) {
        r.fail(k, "PID",
               "property " + str(e.pid) + " is a " + f->second.card + "; " + e.card + " needs a " +
                   expected);
      }
      std::string hint = k == 0 ? "PID is blank, so it defaults to the element id" : "";
      if (e.type != ElementType::kBeam && model_.properties.empty()) {
        hint =
            "the file has no property cards at all (as gmsh writes meshes): INCLUDE it "
            "from a file that defines the PSOLID and its MAT1, or give a material in the "
            "reader options";
      }
      r.fail(k, "PID", "property " + str(e.pid) + " is not defined", hint);
    }
    return it->second;
  }

  void checkProperties() {
    for (const auto& [pid, p] : model_.properties) {
      if (model_.materials.count(p.mid) != 0) continue;
      CardReader r = reopen(property_cards_.at(pid), pid);
      if (const auto f = foreign_materials_.find(p.mid); f != foreign_materials_.end()) {
        r.fail(2, "MID",
               "material " + str(p.mid) + " is a " + f->second.card + "; " + p.card +
                   " needs a MAT1 (FTB supports isotropic materials only)");
      }
      r.fail(2, "MID", "material " + str(p.mid) + " is not defined");
    }
  }

  void checkSolids() {
    Id last_pid = 0;  // elements come in runs of one property: look it up once per run
    for (const auto& [eid, card, element] : element_cards_) {
      const Element& e = *element;
      if (e.type == ElementType::kBeam) continue;
      if (e.pid == last_pid) {
        // checked already
      } else if (const auto p = model_.properties.find(e.pid);
                 p != model_.properties.end() && p->second.kind == Property::Kind::kSolid) {
        last_pid = e.pid;
      } else {
        CardReader r = reopen(card, eid);
        const Property& prop = propertyOrFail(e, r, "PSOLID");
        r.fail(r.blank(2) ? 0 : 2, "PID",
               "property " + str(e.pid) + " is a " + prop.card + "; " + e.card + " needs a PSOLID");
      }
      for (std::size_t j = 0; j < e.nodes.size(); ++j) {
        const std::ptrdiff_t i = nodeIndex(e.nodes[j]);
        if (i < 0) {
          CardReader r = reopen(card, eid);
          nodeOrFail(e.nodes[j], r, 3 + static_cast<int>(j), kSolidNodeNames[j]);
        }
        used_[static_cast<std::size_t>(i)] = 1;
      }
    }
  }

  void checkBeams() {
    bool any_beam_property = false;
    for (const auto& [pid, p] : model_.properties) {
      any_beam_property = any_beam_property || p.kind == Property::Kind::kBeam;
    }
    for (const BeamStage& b : beams_) {
      Element& e = model_.elements.at(b.eid);
      if (!any_beam_property) {
        // gmsh's curve elements: no beam property anywhere, so these are no beams.
        ++skipped_[e.card];
        ++model_.ignored_cards[e.card];
        model_.elements.erase(b.eid);
        continue;
      }
      CardReader r = reopen(b.card, b.eid);
      const bool cbeam = e.card == "CBEAM";
      const Property& p = propertyOrFail(e, r, cbeam ? "PBEAM or PBEAML" : "PBAR or PBARL");
      const bool fits = cbeam ? (p.card == "PBEAM" || p.card == "PBEAML")
                              : (p.card == "PBAR" || p.card == "PBARL");
      if (!fits) {
        r.fail(r.blank(2) ? 0 : 2, "PID",
               "property " + str(e.pid) + " is a " + p.card + "; " + e.card + " needs a " +
                   (cbeam ? "PBEAM or PBEAML" : "PBAR or PBARL"));
      }
      const Node& a = nodeOrFail(e.nodes[0], r, 3, "GA");
      const Node& bnode = nodeOrFail(e.nodes[1], r, 4, "GB");
      const Eigen::Vector3d axis = bnode.x_basic - a.x_basic;
      if (!(axis.norm() > 0.0)) {
        r.fail(4, "GB", "GA and GB are at the same position (zero-length beam)");
      }
      // Messages about the orientation point at the card that wrote it (maybe BAROR).
      const bool own = b.orientation.card == b.card;
      CardReader o(deck_, b.orientation.card, orientation_fields_);
      if (own) o.setId(b.eid);
      const std::string of_beam =
          own ? "" : " (the default orientation of " + e.card + " " + str(b.eid) + ")";
      Eigen::Vector3d v;
      if (b.orientation.kind == OrientationKind::kNode) {
        const Id g0 = b.orientation.g0;
        if (g0 == e.nodes[0] || g0 == e.nodes[1]) {
          o.fail(5, "G0", "the orientation node G0 must differ from GA and GB" + of_beam);
        }
        if (nodeIndex(g0) < 0) o.fail(5, "G0", "node " + str(g0) + " is not defined" + of_beam);
        const Node& n0 = nodeOrFail(g0, o, 5, "G0", false);
        v = n0.x_basic - a.x_basic;
        e.has_orientation_node = true;
        e.orientation_node = g0;
        g0_nodes_.push_back(g0);
      } else {
        v = b.orientation.basic ? b.orientation.v : Eigen::Vector3d(a.cd_axes * b.orientation.v);
      }
      const double v_norm = v.norm();
      if (!(v_norm > 0.0) || axis.cross(v).norm() <= 1e-9 * v_norm * axis.norm()) {
        o.fail(5, b.orientation.kind == OrientationKind::kNode ? "G0" : "X1",
               "the orientation vector is zero or parallel to the beam axis GA-GB" + of_beam,
               "it must point off the axis to define the element's plane 1");
      }
      if (!allFinite(v) || !allFinite(axis)) r.failCard("the beam geometry overflows");
      e.orientation_basic = v;
    }
  }

  void checkSurfaceElements() {
    for (const auto& [name, list] : surfaces_) {
      for (const SurfaceElement& s : list) {
        if (const auto f = foreign_properties_.find(s.pid); f != foreign_properties_.end()) {
          CardReader r = reopen(s.card, s.eid);
          r.fail(r.blank(2) ? 0 : 2, "PID",
                 name + " elements with a " + f->second.card + " property are not supported by FTB",
                 "FTB models parts with solid elements (CTETRA, CHEXA, CPENTA) and beams "
                 "(CBAR, CBEAM)");
        }
        ++skipped_[name];
        ++model_.ignored_cards[name];
      }
    }
  }

  void checkMasses() {
    for (const MassStage& s : masses_) {
      ConcentratedMass& m = model_.masses[s.index];
      CardReader r = reopen(s.card, m.id);
      const Node& node = nodeOrFail(m.node, r, 2, "G");
      if (s.cid == -1) {
        // X1-X3 are the centre of gravity in basic; the inertia is in basic axes.
        m.offset_basic = s.x - node.x_basic;
        m.inertia = s.inertia;
      } else if (s.cid == 0) {
        m.offset_basic = s.x;
        m.inertia = s.inertia;
      } else {
        const Eigen::Matrix3d& R = system(s.cid, r, 3, "CID").axes_basic;
        m.offset_basic = R * s.x;
        m.inertia = R * s.inertia * R.transpose();
      }
      if (!allFinite(m.offset_basic) || !m.inertia.allFinite()) {
        r.failCard("the offset or inertia overflows in the basic system");
      }
    }
  }

  void checkNodeReferences() {
    for (const NodeRefs& refs : node_refs_) {
      for (const NodeRef& ref : refs.refs) {
        const std::ptrdiff_t i = nodeIndex(ref.node);
        if (i < 0) {
          CardReader r = reopen(refs.card, cardId(refs.card));
          r.fail(ref.field, ref.name, "node " + str(ref.node) + " is not defined");
        }
        const std::string& card = deck_.cards()[static_cast<std::size_t>(refs.card)].name;
        if (card != "SPC" && card != "SPC1") used_[static_cast<std::size_t>(i)] = 1;
      }
    }
    for (const SpcRange& range : ranges_) {
      const auto first = std::lower_bound(node_ids_.begin(), node_ids_.end(), range.first);
      const auto last = std::upper_bound(node_ids_.begin(), node_ids_.end(), range.last);
      if (first == last) {
        warn(cardLocation(range.card).str() + ": SPC1 " + str(range.sid) + ": no grid points in " +
             str(range.first) + " THRU " + str(range.last));
      }
      for (auto it = first; it != last; ++it) {
        Spc spc;
        spc.sid = range.sid;
        spc.node = *it;
        spc.components = range.components;
        spc.where = cardLocation(range.card);
        model_.spcs.push_back(spc);
      }
    }
  }

  /// The id in field 1 of a card (for subjects of reopened cards).
  Id cardId(int card) {
    CardReader r(deck_, card, reopen_fields_);
    const BdfField f = r.value(1);
    return f.type == BdfFieldType::kInteger ? f.integer : 0;
  }

  void applyWtmass() {
    if (wtmass_card_ < 0 || wtmass_ == 1.0) return;
    const auto scaled = [&](double& value, const std::string& what) {
      value *= wtmass_;
      if (!std::isfinite(value)) {
        const CardReader r(deck_, wtmass_card_, reopen_fields_);
        r.fail(2, "V1", "this WTMASS makes the mass of " + what + " overflow");
      }
    };
    for (auto& [mid, m] : model_.materials)
      scaled(m.rho, "MAT1 " + str(mid));
    for (auto& [pid, p] : model_.properties)
      scaled(p.nsm, p.card + " " + str(pid));
    for (auto& m : model_.masses) {
      const std::string what = "CONM2 " + str(m.id);
      scaled(m.mass, what);
      for (Eigen::Index i = 0; i < m.inertia.size(); ++i)
        scaled(m.inertia.data()[i], what);
    }
    warn(cardLocation(wtmass_card_).str() + ": PARAM WTMASS " + std::to_string(wtmass_) +
         " applied to densities, non-structural masses and CONM2 masses");
  }

  /// The option material_for_solids_without_property: PSOLIDs for PIDs without a card.
  void addMissingSolidProperties() {
    if (!options_.material_for_solids_without_property) return;
    std::map<Id, std::pair<int, int>> missing;  // pid -> (element count, first element's card)
    for (const auto& [eid, card, element] : element_cards_) {
      const Element& e = *element;
      if (e.type == ElementType::kBeam || model_.properties.count(e.pid) != 0 ||
          foreign_properties_.count(e.pid) != 0) {
        continue;
      }
      auto it = missing.try_emplace(e.pid, 0, card).first;
      ++it->second.first;
    }
    if (missing.empty()) return;
    Material m = *options_.material_for_solids_without_property;
    if (m.id == 0) m.id = model_.materials.empty() ? 1 : model_.materials.rbegin()->first + 1;
    if (const auto it = model_.materials.find(m.id); it != model_.materials.end()) {
      throw InputError(it->second.where, "MAT1 " + str(m.id),
                       "the id of the material for solids without property is taken",
                       "choose another material id in the options (0 picks a free one)");
    }
    m.where = SourceLocation{"(reader options)", 0, 0};
    model_.materials.emplace(m.id, m);
    std::string pids;
    int elements = 0;
    for (const auto& [pid, info] : missing) {
      Property p;
      p.id = pid;
      p.kind = Property::Kind::kSolid;
      p.mid = m.id;
      p.card = "PSOLID";
      p.where = cardLocation(info.second);
      model_.properties.emplace(pid, p);
      property_cards_[pid] = info.second;
      pids += (pids.empty() ? "" : ", ") + str(pid);
      elements += info.first;
    }
    warn(deck_.topFile() + ": " + std::to_string(elements) +
         " solid elements have no property card for PID " + pids +
         "; they get a PSOLID with "
         "material " +
         str(m.id) + " from the reader options");
  }

  void finish() {
    resolveCoordinateSystems();
    resolveGrids();
    node_ids_.reserve(model_.nodes.size());
    for (const auto& entry : model_.nodes)
      node_ids_.push_back(entry.first);
    // Meshers number nodes densely: then a table indexed by id replaces binary searches.
    if (!node_ids_.empty() && node_ids_.back() <= 4 * static_cast<Id>(node_ids_.size()) + 1024) {
      dense_index_.assign(static_cast<std::size_t>(node_ids_.back()) + 1, -1);
      for (std::size_t i = 0; i < node_ids_.size(); ++i) {
        dense_index_[static_cast<std::size_t>(node_ids_[i])] = static_cast<std::int32_t>(i);
      }
    }
    used_.assign(node_ids_.size(), 0);
    addMissingSolidProperties();
    checkProperties();
    checkSolids();
    checkBeams();
    checkSurfaceElements();
    checkMasses();
    checkNodeReferences();
    applyWtmass();
    reportUnconnected();
    reportIgnored();
  }

  void reportUnconnected() {
    std::vector<Id> loose;
    for (std::size_t i = 0; i < node_ids_.size(); ++i) {
      if (!used_[i]) loose.push_back(node_ids_[i]);
    }
    if (loose.empty()) return;
    std::sort(g0_nodes_.begin(), g0_nodes_.end());
    std::size_t only_g0 = 0;
    for (Id id : loose)
      only_g0 += std::binary_search(g0_nodes_.begin(), g0_nodes_.end(), id);
    std::string list;
    for (std::size_t i = 0; i < loose.size() && i < 5; ++i)
      list += (i ? ", " : "") + str(loose[i]);
    if (loose.size() > 5) list += ", ...";
    std::string msg = deck_.topFile() + ": " + std::to_string(loose.size()) +
                      " grid points belong to no element, RBE or CONM2 (" + list + ")";
    if (only_g0 > 0) msg += "; " + std::to_string(only_g0) + " of them only orient beams (G0)";
    warn(msg);
  }

  void reportIgnored() {
    constexpr int kListed = 30;  // one readable line, also for a file full of unknown names
    std::string ignored;
    int kinds = 0;
    for (const auto& [name, count] : model_.ignored_cards) {
      const auto skipped = skipped_.find(name);
      const int rest = count - (skipped == skipped_.end() ? 0 : skipped->second);
      if (rest <= 0) continue;
      if (++kinds > kListed) continue;
      if (!ignored.empty()) ignored += ", ";
      ignored += name + " (" + std::to_string(rest);
      if (!isKnownIgnorable(name) && !isForeignProperty(name) && !isForeignMaterial(name)) {
        const std::string guess = closestMatch(name, supportedNames());
        if (!guess.empty()) ignored += "; did you mean " + guess + "?";
      }
      ignored += ")";
    }
    if (kinds > kListed) ignored += " and " + std::to_string(kinds - kListed) + " more kinds";
    if (!ignored.empty()) warn(deck_.topFile() + ": ignored cards: " + ignored);
    if (!skipped_.empty()) {
      std::string list;
      for (const auto& [name, count] : skipped_) {
        if (!list.empty()) list += ", ";
        list += std::to_string(count) + " " + name;
      }
      warn(deck_.topFile() + ": skipped " + list +
           " elements without a property of their kind (curve and surface elements as gmsh "
           "writes them for the boundary of a volume mesh)");
    }
  }

  void warn(const std::string& message) {
    if (options_.log_warnings) spdlog::warn("{}", message);
    if (warnings_out_ != nullptr) warnings_out_->push_back(message);
  }

  const BdfDeck& deck_;
  const BdfReadOptions& options_;
  std::vector<std::string>* warnings_out_;
  FeModel model_;
  std::vector<Field> fields_, reopen_fields_, orientation_fields_;

  // GRDSET, BAROR, BEAMOR, PARAM WTMASS
  int grdset_card_ = -1;
  Id grdset_cp_ = 0;
  Id grdset_cd_ = 0;
  int grdset_ps_ = 0;
  BeamDefaults baror_, beamor_;
  double wtmass_ = 1.0;
  int wtmass_card_ = -1;

  // staged checks
  std::vector<GridStage> grids_;
  std::map<Id, CordStage> cords_;
  struct ElementCard {
    Id eid;
    int card;
    Element* element;  // std::map nodes stay put; beams are erased only after all checks
  };
  std::vector<ElementCard> element_cards_;
  std::vector<BeamStage> beams_;
  std::map<Id, int> property_cards_;
  std::unordered_map<Id, int> other_element_ids_;
  std::vector<MassStage> masses_;
  std::vector<NodeRefs> node_refs_;
  std::vector<SpcRange> ranges_;
  std::map<std::string, std::vector<SurfaceElement>> surfaces_;
  std::map<Id, Foreign> foreign_properties_, foreign_materials_, foreign_systems_;
  std::map<std::string, int> skipped_;
  std::vector<Id> node_ids_;
  std::vector<std::int32_t> dense_index_;  ///< node id -> index in node_ids_, when ids are dense
  std::vector<unsigned char> used_;
  std::vector<Id> g0_nodes_;
};

}  // namespace

FeModel readBdf(const std::string& path) {
  return readBdf(path, BdfReadOptions{});
}

FeModel readBdf(const std::string& path, const BdfReadOptions& options,
                std::vector<std::string>* warnings) {
  const BdfDeck deck = BdfDeck::fromFile(path, options.max_include_depth);
  return Reader(deck, options, warnings).read();
}

FeModel readBdfText(std::string text, const std::string& name, const BdfReadOptions& options,
                    std::vector<std::string>* warnings) {
  const BdfDeck deck = BdfDeck::fromText(std::move(text), name, options.max_include_depth);
  return Reader(deck, options, warnings).read();
}

}  // namespace ftb::fe
