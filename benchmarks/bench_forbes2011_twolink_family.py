"""Two-link designs under a chosen weight family, outside the default DAG (issue 12, item 4):
``python benchmarks/bench_forbes2011_twolink_family.py FAMILY SCALE [only]`` with FAMILY
``position_noise`` (the default of twolink.yaml) or ``torque_noise`` (the family used before
issue 12: no Kp penalty). SCALE multiplies every sigma of twolink.yaml (option weight_scale);
J2 is proportional to it, so a run with SCALE = 1 ``only`` (Table 4 alone) gives J1 = J2 at
the printed row 1, and SCALE = 166.2870 / J1 refits it (torque_noise: 1.16662). Writes
/tmp/f11/pn_<FAMILY>_<SCALE>.json and prints Table 4.
"""
import json, sys, time
from replicate.io.tables import jsonable
from replicate.forbes2011.results import table4, twolink_decoupled as decoupled, twolink_full_order as full_order, twolink_ordering as ordering
opts = {"weights_family": sys.argv[1], "weight_scale": float(sys.argv[2])}
out = {}
for name, mod in (("table4", table4), ("twolink_decoupled", decoupled), ("twolink_full_order", full_order)):
    if len(sys.argv) > 3 and name != "table4":
        continue
    t = time.time()
    r = mod.compute(opts, "data/forbes2011")
    out[name] = jsonable(dict(r.values))
    print(name, round(time.time() - t, 1), "s", flush=True)
if len(out) == 3:
    out["twolink_ordering"] = jsonable(dict(ordering.compute({}, "data/forbes2011", out).values))
import os
os.makedirs("/tmp/f11", exist_ok=True)
json.dump(out, open(f"/tmp/f11/pn_{sys.argv[1]}_{sys.argv[2]}.json", "w"))
t4 = out["table4"]
print("J2_at_published", t4["J2_at_published"], "J2_optimized", t4["J2_optimized"], "chain", t4["J2_optimized_chain"])
print("Kp_optimized", t4["Kp_optimized"][-1])
