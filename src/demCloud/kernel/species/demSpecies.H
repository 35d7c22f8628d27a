/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Material parameters (kept apart from per-contact state):
      speciesParams   one particle species (diameter or size range, density,
                      E, nu, e, mu, optional linear stiffness kn)
      wallMaterial    parameters of a wall for particle-wall pairs
      pairOverride    explicit per-pair values replacing the mixing rules
      pairParams      the derived per-pair constants used by the contact laws
      contactOptions  case-wide choices of the contact laws (tangential
                      dashpot, normal force clipped at zero, rolling model)
      demSpeciesTable species + wall materials -> pairParams tables

    Mixing rules (docs/dem-kernel.md, docs/verification/contactLaws.md):
      1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j,  1/G* = (2-nu_i)/G_i + (2-nu_j)/G_j
      (a rigid wall drops its own term: E* = E_i/(1-nu_i^2), G* = G_i/(2-nu_i))
      e_ij = (e_i + e_j)/2,  mu_ij = (mu_i + mu_j)/2,  muR_ij = (muR_i + muR_j)/2,
      kn_ij = 2 kn_i kn_j/(kn_i + kn_j) when both species give kn, else derived
      from E* (equal maximum overlap to Hertz at the characteristic velocity).
      Particle-wall e, mu, muR: wallPairRule (wall: the wall's, species: the
      species', mean: the average), unless a wall pair override gives them.
\*---------------------------------------------------------------------------*/
#ifndef demSpecies_H
#define demSpecies_H

#include <optional>
#include <string>
#include <vector>
#include <map>
#include <utility>

namespace Foam
{
namespace dem
{

struct speciesParams
{
    std::string name = "species";
    double diameter = 0;        //!< nominal (mono or mean) diameter [m]
    double diameterMin = 0;     //!< size range lower bound (0: monodisperse)
    double diameterMax = 0;     //!< size range upper bound (0: monodisperse)
    double density = 0;         //!< [kg/m^3]
    double youngsModulus = 0;   //!< E [Pa]
    double poissonRatio = 0.3;  //!< nu in (-1, 0.5)
    double restitution = 0.9;   //!< e in [0, 1] (0: critical damping)
    double friction = 0.5;      //!< mu_t >= 0
    double rollingFriction = 0; //!< mu_r >= 0 (rolling resistance, if a model is on)
    std::optional<double> kn;   //!< linear normal stiffness [N/m], > 0 if given

    double dMin() const { return diameterMin > 0 ? diameterMin : diameter; }
    double dMax() const { return diameterMax > 0 ? diameterMax : diameter; }

    //- Throws parameterError for impossible values
    void validate() const;
};

struct wallMaterial
{
    std::string name = "wall";
    double youngsModulus = 0;
    double poissonRatio = 0.3;
    double restitution = 0.9;
    double friction = 0.5;
    double rollingFriction = 0;
    std::optional<double> kn;
    //- Rigid wall: no wall compliance (E and nu unused), the exact limit
    //  E* = E_p/(1-nu_p^2), G* = G_p/(2-nu_p); m* = m and R* = R as always
    bool rigid = false;

    void validate() const;
};

//- Which restitution, friction and rolling friction a particle-wall pair takes
enum class wallPairRule { wall, species, mean };
wallPairRule wallPairRuleFromName(const std::string& name);
std::string wallPairRuleName(wallPairRule r);

enum class rollingModelType { none, constantTorque, epsd };
rollingModelType rollingModelFromName(const std::string& name);
std::string rollingModelName(rollingModelType t);

//- Case-wide choices of the contact laws
struct contactOptions
{
    bool tangentialDamping = true;   //!< false: no tangential dashpot
    //- Clip the total normal force at zero (no attraction near separation;
    //  raises the effective restitution above e, see contactLaws.md)
    bool clipNormalForce = false;
    rollingModelType rolling = rollingModelType::none;
    double rollingDampingRatio = 0.3;   //!< EPSD viscous damping, fraction of critical
    wallPairRule wallRule = wallPairRule::wall;

    void validate() const;
};

struct pairOverride
{
    std::optional<double> restitution;
    std::optional<double> friction;
    std::optional<double> rollingFriction;
    std::optional<double> kn;
    std::optional<double> ktOverKn;

    void validate(const std::string& context) const;
};

//- Derived constants of one pair (species-species or wall-species)
struct pairParams
{
    std::string name;
    double Estar = 0;      //!< effective Young's modulus
    double Gstar = 0;      //!< effective shear modulus
    double e = 1;          //!< restitution
    double mu = 0;         //!< friction
    double muR = 0;        //!< rolling friction
    double kn = 0;         //!< linear normal stiffness
    double kt = 0;         //!< linear tangential stiffness
    double ktOverKn = 0;
    double beta = 0;       //!< -ln e / sqrt(ln^2 e + pi^2)
    double etaNFactor = 0; //!< eta_n = etaNFactor*sqrt(m*)  (linear)
    double etaTFactor = 0; //!< eta_t = etaTFactor*sqrt(m*)  (linear)
    double hertzDamp = 0;  //!< 2 sqrt(5/6) beta (Hertz-Mindlin)
    double hertzDampN = 0; //!< hertzDamp*sqrt(2 E*): gamma_n = hertzDampN sqrt(a m*)
    double hertzDampT = 0; //!< hertzDamp*sqrt(8 G*): gamma_t = hertzDampT sqrt(a m*)
    double mRefMin = 0;    //!< smallest effective mass (stability)
    double rRefMin = 0;    //!< effective radius of the smallest pair
    bool clipFn = false;   //!< total normal force clipped at zero
    double kRollFactor = 0;   //!< EPSD: k_r = kRollFactor kn R*^2 (2.25 muR^2)
    double rollDampRatio = 0; //!< EPSD damping ratio (C_r = 2 ratio sqrt(I_r k_r))
};

class demSpeciesTable
{
    std::vector<speciesParams> species_;
    std::vector<wallMaterial> walls_;
    std::map<std::pair<int, int>, pairOverride> overrides_;
    std::map<std::pair<int, int>, pairOverride> wallOverrides_;
    std::vector<pairParams> pairs_;
    std::vector<pairParams> wallPairs_;
    contactOptions options_;
    double vChar_ = 1.0;
    bool built_ = false;

    pairParams mix
    (
        const std::string& name,
        const speciesParams& si, const speciesParams& sj,
        double mNom, double rNom, double mMin, double rMin,
        const pairOverride* ovr
    ) const;
    pairParams mixWall
    (
        const speciesParams& si, const wallMaterial& w,
        double mNom, double rNom, double mMin, double rMin,
        const pairOverride* ovr
    ) const;
    //- Derived constants from E*, G*, e, mu, muR, kn (shared by both mixes)
    void derive
    (
        pairParams& p, std::optional<double> kn, double mNom, double rNom,
        double mMin, double rMin, const pairOverride* ovr
    ) const;

public:
    //- Add a species (validated), returns its index
    int addSpecies(const speciesParams& s);
    //- Add a wall material (validated), returns its index
    int addWallMaterial(const wallMaterial& w);
    //- Explicit per-pair values for species i,j (symmetric)
    void setOverride(int i, int j, const pairOverride& o);
    //- Explicit values for wall material w against species i
    void setWallOverride(int w, int i, const pairOverride& o);
    //- Characteristic impact velocity used to derive kn from E (and Hertz t_c)
    void setCharacteristicVelocity(double v);
    //- Contact-law options (validated)
    void setContactOptions(const contactOptions& o);
    const contactOptions& options() const { return options_; }
    double characteristicVelocity() const { return vChar_; }

    //- Compute the pair tables (called by the system at start)
    void build();

    int nSpecies() const { return static_cast<int>(species_.size()); }
    int nWallMaterials() const { return static_cast<int>(walls_.size()); }
    const speciesParams& species(int i) const { return species_[i]; }
    const wallMaterial& wall(int w) const { return walls_[w]; }
    int speciesIndex(const std::string& name) const;
    //- The explicit values given for wall material w against species i
    //  (nullptr: none, the wallPairRule alone decides)
    const pairOverride* wallOverride(int w, int i) const
    {
        const auto it = wallOverrides_.find({w, i});
        return it == wallOverrides_.end() ? nullptr : &it->second;
    }

    const pairParams& pair(int i, int j) const
    {
        return pairs_[i*species_.size() + j];
    }
    const pairParams& wallPair(int w, int i) const
    {
        return wallPairs_[w*species_.size() + i];
    }
    const std::vector<pairParams>& pairs() const { return pairs_; }
    const std::vector<pairParams>& wallPairs() const { return wallPairs_; }
    bool built() const { return built_; }

    //- Restitution -> beta = -ln e/sqrt(ln^2 e + pi^2) (0 for e = 1, 1 for e = 0)
    static double betaFromRestitution(double e);

    //- One line per pair: the combined e, mu, muR and where they came from
    std::string summary() const;
};

} // namespace dem
} // namespace Foam

#endif
