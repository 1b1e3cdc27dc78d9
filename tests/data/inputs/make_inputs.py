#!/usr/bin/env python3
"""Writes the small hull and lid files of tests/data/inputs (run from that folder).

Box 4 m x 2 m, draft 1 m, body axes (x forward, y port, z up, waterline z = 0), panels of
1 m x 1 m (0.5 m across the ends), vertices counter-clockwise seen from the fluid (normals
out of the body). The lid is the waterplane z = 0, 4 x 2 panels, normal +z.
"""

L, B, T = 4.0, 2.0, 1.0
NX, NY, NZ = 4, 2, 1


def quad(a, b, c, d):
    return [a, b, c, d]


def box_wet():
    xs = [-L / 2 + L * i / NX for i in range(NX + 1)]
    ys = [-B / 2 + B * j / NY for j in range(NY + 1)]
    zs = [-T + T * k / NZ for k in range(NZ + 1)]
    p = []
    for i in range(NX):  # bottom z = -T, normal -z: counter-clockwise seen from below
        for j in range(NY):
            x0, x1, y0, y1 = xs[i], xs[i + 1], ys[j], ys[j + 1]
            p.append(quad((x0, y0, -T), (x0, y1, -T), (x1, y1, -T), (x1, y0, -T)))
    for i in range(NX):  # port side y = +B/2, normal +y
        for k in range(NZ):
            x0, x1, z0, z1 = xs[i], xs[i + 1], zs[k], zs[k + 1]
            p.append(quad((x0, B / 2, z0), (x0, B / 2, z1), (x1, B / 2, z1), (x1, B / 2, z0)))
    for i in range(NX):  # starboard side y = -B/2, normal -y
        for k in range(NZ):
            x0, x1, z0, z1 = xs[i], xs[i + 1], zs[k], zs[k + 1]
            p.append(quad((x0, -B / 2, z0), (x1, -B / 2, z0), (x1, -B / 2, z1), (x0, -B / 2, z1)))
    for j in range(NY):  # bow x = +L/2, normal +x
        for k in range(NZ):
            y0, y1, z0, z1 = ys[j], ys[j + 1], zs[k], zs[k + 1]
            p.append(quad((L / 2, y0, z0), (L / 2, y1, z0), (L / 2, y1, z1), (L / 2, y0, z1)))
    for j in range(NY):  # stern x = -L/2, normal -x
        for k in range(NZ):
            y0, y1, z0, z1 = ys[j], ys[j + 1], zs[k], zs[k + 1]
            p.append(quad((-L / 2, y0, z0), (-L / 2, y0, z1), (-L / 2, y1, z1), (-L / 2, y1, z0)))
    return p


def lid(up=True, only=None):
    xs = [-L / 2 + L * i / NX for i in range(NX + 1)]
    ys = [-B / 2 + B * j / NY for j in range(NY + 1)]
    p = []
    for i in range(NX):
        for j in range(NY):
            x0, x1, y0, y1 = xs[i], xs[i + 1], ys[j], ys[j + 1]
            q = quad((x0, y0, 0.0), (x1, y0, 0.0), (x1, y1, 0.0), (x0, y1, 0.0))
            p.append(q if up else q[::-1])
    return p if only is None else p[:only]


def num(v):
    return f"{v:.17g}"


def gdf(name, panels, title, scale=1.0):
    with open(name, "w") as f:
        f.write(title + "\n1 9.80665   ULEN GRAV\n0 0   ISX ISY\n%d   NPAN\n" % len(panels))
        for q in panels:
            for v in q:
                f.write(" ".join(num(c * scale) for c in v) + "\n")


def stl(name, panels, move=None):
    """ASCII STL, each quad split (0,1,2), (0,2,3); move = (triangle, corner, new point)."""
    tris = []
    for q in panels:
        tris += [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]
    if move:
        t, c, pt = move
        tris[t][c] = pt
    with open(name, "w") as f:
        f.write("solid box\n")
        for t in tris:
            f.write("facet normal 0 0 0\nouter loop\n")
            for v in t:
                f.write("vertex " + " ".join(num(c) for c in v) + "\n")
            f.write("endloop\nendfacet\n")
        f.write("endsolid box\n")


gdf("box_wet.gdf", box_wet(), "box 4 x 2 x 1 m, wetted surface only (open at z = 0)")
gdf("box_with_lid.gdf", box_wet() + lid(True), "box with its lid at z = 0, lid normals +z")
gdf("box_with_lid_down.gdf", box_wet() + lid(False), "box with its lid at z = 0, lid normals -z")
gdf("box_lid.gdf", lid(True), "lid of box_wet.gdf: waterplane z = 0, normals +z")
gdf("box_lid_partial.gdf", lid(True, 4), "half a lid of box_wet.gdf (4 of 8 panels)")
gdf("box_coords_1e300.gdf", box_wet(), "box_wet.gdf with every coordinate times 1e300", 1e300)
# One corner of one triangle (corner 2 of triangle 27, on the starboard side) moved far
# forward onto the waterline, to x = 3.4e9 m (beyond the readers' coordinate limit of 1e7 m)
# and to x = 3.4e4 m (within it: refused by the extent check before paving).
# A header that claims 2^31 - 1 panels (beyond the readers' 2e9 limit for any count).
with open("box_npan_huge.gdf", "w") as f:
    f.write("box with an absurd panel count\n1 9.80665   ULEN GRAV\n0 0   ISX ISY\n"
            "2147483647   NPAN\n-2 -1 -1\n")
stl("box_stray_vertex_3e9.stl", box_wet(), (27, 2, (3.4e9, -1.0, 0.0)))
stl("box_stray_vertex_3e4.stl", box_wet(), (27, 2, (3.4e4, -1.0, 0.0)))

# Vessels on that box: 1025 kg/m³ x 8 m³ = 8200 kg; KB = 0.5 m, BM = B²/(12 T) = 0.333 m, so
# the metacentre is 0.167 m below the waterline: G at z = -0.3 m is stable, at +1000 m not.
VESSEL = """{
  "format": "davit-vessel", "version": 1,
  "name": "%(name)s",
  "hull": "box_wet.gdf",%(lid)s
  "draft": 1.0,
  "reference_point": [0.0, 0.0],
  "mass": 8200.0,
  "centre_of_gravity": [0.0, 0.0, %(zg)s],
  "radii_of_gyration": [0.7, 1.2, 1.2],
  "particulars": {"lpp": 4, "beam": 2, "draft": 1, "cb": 1, "cm": 1, "bilge_radius": 0},
  "points": {"crane_tip": [0.0, -3.0, 3.0], "lifting_point": [0.0, 0.0, 1.0]},
  "roll_damping": {"model": "percent_critical", "percent_critical": 5}%(extra)s
}
"""


def vessel(name, zg="-0.3", lid="", extra="", replace=()):
    text = VESSEL % {"name": name, "zg": zg, "lid": lid, "extra": extra}
    for a, b in replace:
        assert a in text, a
        text = text.replace(a, b, 1)
    with open(name + ".json", "w") as f:
        f.write(text)


vessel("box_vessel")
vessel("box_unstable", zg="1000.0")
vessel("box_vessel_lid", lid='\n  "lid": "box_lid.gdf",')
vessel("vessel_mass_1e999", replace=[('"mass": 8200.0', '"mass": 1e999')])
vessel("vessel_version_string", replace=[('"version": 1', '"version": "1"')])
# Item 4: a hull file that does not exist is named with the vessel and the key.
vessel("vessel_hull_missing", replace=[('"hull": "box_wet.gdf"', '"hull": "box_missing.gdf"')])
# Item 1 of issue 15: an external stiffness of 1e308 (matrix entries are limited to 1e20).
vessel("vessel_external_1e308",
       extra=',\n  "external_stiffness": [[1e308, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], '
       '[0, 0, 0, 0, 0, 0],\n    [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0]]')

STUDY = """{
  "format": "davit-study", "version": 1,
  "name": "box pair",
  "ship": "%(ship)s",
  "boat": "box_vessel.json",
  "placement": { "side": "starboard", "gap_m": 1.5, "longitudinal_offset_m": 0.0, "yaw_deg": 0.0 },
  "environment": { "rho_kg_m3": 1025.0, "g_m_s2": 9.80665 },
  "sea": { "name": "test", "spectrum": "jonswap", "hs_m": 1.25, "tp_s": 7.5, "gamma": 3.3 },
  "speeds_kn": [0],
  "headings_deg": [180],
  "omega_rad_s": { "from": 0.5, "to": 1.5, "step": 0.5 },
  "statistic": "significant",
  "limits": {},
  "hydro": { "lids": true, "omega_e_max_rad_s": 2.0, "omega_e_step_rad_s": 0.5 }
}
"""


def study(name, ship="box_vessel.json", replace=()):
    text = STUDY % {"ship": ship}
    for a, b in replace:
        assert a in text, a
        text = text.replace(a, b, 1)
    with open(name + ".davit", "w") as f:
        f.write(text)


study("study_ok")
study("study_unstable_ship", ship="box_unstable.json")
study("study_ship_dev_zero", ship="/dev/zero")
study("study_placement_gap", replace=[('"gap_m": 1.5', '"gap": 20')])
study("study_sea_Hs_m", replace=[('"hs_m": 1.25', '"Hs_m": 5')])
study("study_speed_kn", replace=[('"speeds_kn": [0]', '"speeds_kn": [0], "speed_kn": [12]')])
study("study_placement_number",
      replace=[('{ "side": "starboard", "gap_m": 1.5, "longitudinal_offset_m": 0.0, '
                '"yaw_deg": 0.0 }', '20')])
study("study_sea_string", replace=[('"sea": {', '"sea": "rough", "unused": {')])
study("study_environment_list",
      replace=[('{ "rho_kg_m3": 1025.0, "g_m_s2": 9.80665 }', '[1025.0, 9.80665]')])
study("study_hydro_null",
      replace=[('{ "lids": true, "omega_e_max_rad_s": 2.0, "omega_e_step_rad_s": 0.5 }', 'null')])
study("study_version_true", replace=[('"version": 1', '"version": true')])
study("study_format_number", replace=[('"format": "davit-study"', '"format": 7')])
study("study_hs_1e999", replace=[('"hs_m": 1.25', '"hs_m": 1e999')])
study("study_duplicate_key", replace=[('"hs_m": 1.25', '"hs_m": 1.25, "hs_m": 5')])
study("study_limit_typo", replace=[('"limits": {}', '"limits": {"boat_rol": 5}')])
study("study_rho_negative", replace=[('"rho_kg_m3": 1025.0', '"rho_kg_m3": -1')])
# Item 1: denormal frequencies and speeds, and a ship with an absurd external stiffness.
study("study_omega_denormal",
      replace=[('{ "from": 0.5, "to": 1.5, "step": 0.5 }', '[1e-320, 0.5, 1.0]')])
study("study_speed_denormal", replace=[('"speeds_kn": [0]', '"speeds_kn": [1e-320]')])
study("study_ship_external_1e308", ship="vessel_external_1e308.json")
