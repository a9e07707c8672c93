#pragma once
// Identification: the standard inertial parameters as unknowns, the base parameters (Khalil and
// Bennis' regrouping) and the regressor tau = Y(q, qd, qdd) beta. Sources: generator/src/identify/.
//
// Standard parameters (Khalil's names and order), per link j = 1..n of the kinematic tree (one
// link per moving joint; fixed links are merged into their parent first):
//   XXj XYj XZj YYj YZj ZZj   the inertia tensor about the origin of the link frame, in that frame
//   MXj MYj MZj               the first moment m c (c: the centre of mass in the link frame)
//   Mj                        the mass
//   Iaj                       the armature (motor inertia referred to the link side), if declared
//   Fvj                       the viscous friction coefficient, if declared
//   Fcpj Fcnj                 the Coulomb friction for qd > 0 and for qd < 0, if declared
//                             (the model's `coulomb: [Fc_pos, Fc_neg]`; Khalil's FS split by sign)
// The link frame is symdyn's body frame: Craig's {j} for a modified-DH table and a URDF joint's
// child frame; for a standard-DH table it is the joint frame {j-1} Rz(theta_j) Dz(d_j), where
// the standard table's inertia is moved to (see kinematics.hpp).
//
// tau is linear in them. Grouping (regroup.hpp: the part of a link that rotation about its
// joint does not change moves into the parent) leaves combinations such as
// ZZR1 = ZZ1 + YY2 + ...; combinations that still have no effect, or whose regressor columns
// depend on earlier ones, are then found numerically at random states (exact zero columns are
// eliminated; a dependent column's coefficients, rational where the geometry is, are folded
// into the parameters it depends on). What is left are the base parameters: their regressor
// columns are independent, and their number is the rank of the standard regressor.

#include <ginac/ginac.h>

#include <array>
#include <string>
#include <vector>

#include "symdyn/kinematics.hpp"
#include "symdyn/model.hpp"
#include "symdyn/symbols.hpp"

namespace symdyn::identify {

// Khalil's order of one link's standard parameters.
enum class Kind { XX, XY, XZ, YY, YZ, ZZ, MX, MY, MZ, M, Ia, Fv, Fcp, Fcn };
inline constexpr int kInertialKinds = 10;  // XX .. M
const char* kind_name(Kind k);

struct StandardParameter {
  std::string name;  // "XX1"
  int link = 0;      // 0-based body of the tree
  Kind kind = Kind::XX;
  GiNaC::ex symbol;  // a GiNaC symbol named `name`
  GiNaC::ex value;  // the model's value (exact; may contain the model's symbolic parameters)
};

struct BaseParameter {
  std::string name;  // "ZZR1", "XY2": an R when it groups other parameters
  int link = 0;
  Kind kind = Kind::XX;  // the entry it is named after
  GiNaC::ex formula;     // linear in the standard parameters' symbols
  // For XX..M: its regressor column is tau of the tree whose only inertial parameters are
  // these (inertia about the link origin, first moment, mass; Kind order XX..M) on `link`.
  std::array<GiNaC::ex, kInertialKinds> direction{};
};

struct BaseParameters {
  std::vector<StandardParameter> standard;  // link by link, in Kind order
  std::vector<BaseParameter> base;          // link by link, in Kind order
  std::vector<int> eliminated;  // standard parameters (indices) that no base parameter holds
  std::vector<int> grouped;     // standard parameters held only inside other links' or kinds'
  int numerically_grouped = 0;  // dependencies found numerically beyond the regrouping rules
};

// The standard parameters of `tree` (the model's tree; its bodies' values become `value`) and
// the base parameters. Throws InputError when a dependency beyond the grouping rules has a
// coefficient that depends on a symbolic geometry parameter.
BaseParameters base_parameters(const Model& model, const SymbolTable& sym, const SymTree& tree);

// `tree` with every body's inertial parameters replaced by the symbols of `standard` (as in
// `generate --identify`): moments about the link origins, armature and friction where declared.
SymTree standard_tree(const SymTree& tree, const std::vector<StandardParameter>& standard);

// The standard parameters of `tree` (symbols named XX1 ..; values from the tree).
std::vector<StandardParameter> standard_parameters(const SymTree& tree);

// `generate --identify` (links empty: every link) and `--identify-links` (1-based link
// numbers). declare_unknowns adds the standard parameters of those links to the model's
// symbolic parameters (InputError for a link number out of range, or a name the model already
// uses); unknown_tree, on the tree built from that model, makes them its inertial parameters.
void declare_unknowns(Model& model, const std::vector<int>& links);
SymTree unknown_tree(const SymTree& tree, const SymbolTable& symbols, const std::vector<int>& links);

enum class Format { Text, Latex, Json };
// `symdyn inspect MODEL --base-parameters`: the grouping formulas, SYMORO style, and the
// eliminated parameters.
std::string print_base_parameters(const Model& model, Format format);

}  // namespace symdyn::identify
