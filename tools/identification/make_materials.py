#!/usr/bin/env python3
"""Writes the identification readings' material files (docs/model-identification.md §2).

    python3 tools/identification/make_materials.py            (from the repository root)

data/materials/reading-{a,b,c,d}.mat and, for the Fig. 21 bond-strength series "in the units of the
reading", reading-{a,b,c,d}-bond{50,70,80}.mat (the 500 of the series is the reading itself). The rock
section is paper.mat's in every file (in half-space mode only its friction acts; docs/rock-face.md).
Standard library only; the files are committed, this script is how they were made.
"""
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
MAT = ROOT / "data" / "materials"

ROCK = """[rock]
# paper Table 1 as in paper.mat (half-space mode: only the friction 0.5 of the faces acts).
density = 2650
contact_modulus = 5.7e9
ks_factor = 2.0
kn_factor = 5.2
friction = 0.5
bond_modulus = 5.7e9
bond_ks_factor = 1.0
bond_kn_factor = 2.6
bond_tensile_strength = 38e6
bond_shear_strength = 38e6
bond_radius_multiplier = 1.0
"""

# reading -> (header lines, contact lines, bond modulus [Pa], strength unit [Pa], unit text)
READINGS = {
    "a": (
        ["Reading a, Table 2 as printed (= paper.mat, `paper-literal`): linear contact E_c = 85 MPa",
         "(k_n = k_s = 2 D E_c), parallel bonds Ē_c = 85 MPa with strengths 500 MPa. The bond failure",
         "strain σ̄_c/Ē_c = 5.9 (590 %) is far outside real materials (protocol row P3); kept because",
         "the rule runs the text as printed."],
        ["contact_modulus = 85e6", "kn_factor = 2.0", "ks_factor = 2.0"],
        85e6, 1e6, "MPa"),
    "b": (
        ["Reading b: as a, but the bond strengths in kPa (500 kPa): the fibres of a fibre-laden proppant",
         "give the pillar cohesion, not a ceramic's strength; kPa is the unit of a granular pack's",
         "cohesion, and a fibre-bonded pack fails at percent strains: σ̄_c/Ē_c = 500 kPa / 85 MPa",
         "= 0.59 %. Grain contact unchanged (E_c = 85 MPa)."],
        ["contact_modulus = 85e6", "kn_factor = 2.0", "ks_factor = 2.0"],
        85e6, 1e3, "kPa"),
    "c": (
        ["Reading c: E_c and Ē_c in GPa (85 GPa), as Table 1 prints the rock's; 85 GPa is a ceramic",
         "proppant grain's modulus. Strengths 500 MPa as printed: failure strain 500 MPa / 85 GPa",
         "= 0.59 %. Linear contact k_n = k_s = 2 D E_c."],
        ["contact_modulus = 85e9", "kn_factor = 2.0", "ks_factor = 2.0"],
        85e9, 1e6, "MPa"),
    "d": (
        ["Reading d: Hertz-Mindlin grains (real spheres touch as Hertzian contacts) with E = 85 GPa",
         "(ceramic 100-300, sand 70-95 GPa), nu = 0.22; bonds of grain modulus Ē = E = 85 GPa and the",
         "failure strain of b and c, 0.59 % (strength 500 MPa), so d differs from c by the contact law",
         "only. contact_modulus = 85e9 is used only where a linear stiffness bound is needed (the",
         "half-space face's density-scaling rate, FractureFaces; material validation against the",
         "linear rock section): the grain-grain, grain-platen and grain-face contacts are Hertz-Mindlin",
         "(pair_contact_model, make_wall_contact)."],
        ["contact_model = hertz-mindlin", "youngs_modulus = 85e9", "poisson_ratio = 0.22",
         "contact_modulus = 85e9", "kn_factor = 2.0", "ks_factor = 2.0"],
        85e9, 1e6, "MPa"),
}


def text(reading, strength):
    head, contact, bond_modulus, unit, unit_text = READINGS[reading]
    lines = ["# Model identification (docs/model-identification.md §2), " +
             "made by tools/identification/make_materials.py."]
    lines += ["# " + h for h in head]
    if strength != 500:
        lines.append(f"# Fig. 21 bond-strength series in the units of the reading: strengths {strength} "
                     f"{unit_text} (failure strain {strength * unit / bond_modulus:.3g}).")
    lines.append("# Format: dem_engine/material_file.hpp (SI).")
    lines.append("")
    lines.append(ROCK)
    lines.append("[proppant]")
    lines.append("density = 2650")
    lines += contact
    lines.append("friction = 0.9")
    lines.append(f"bond_modulus = {bond_modulus:g}")
    lines.append("bond_kn_factor = 1.0")
    lines.append("bond_ks_factor = 1.0")
    lines.append(f"bond_tensile_strength = {strength * unit:g}")
    lines.append(f"bond_shear_strength = {strength * unit:g}")
    lines.append("bond_radius_multiplier = 1.0")
    return "\n".join(lines) + "\n"


def main():
    for r in READINGS:
        (MAT / f"reading-{r}.mat").write_text(text(r, 500))
        for s in (50, 70, 80):
            (MAT / f"reading-{r}-bond{s}.mat").write_text(text(r, s))


if __name__ == "__main__":
    main()
