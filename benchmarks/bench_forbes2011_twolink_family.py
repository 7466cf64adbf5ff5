"""Two-link designs under the position-noise weight family (issue 12, item 4), outside the
default DAG: ``python benchmarks/bench_forbes2011_twolink_family.py SCALE [only]``.

SCALE multiplies every sigma (option weight_scale); J2 is proportional to it, so a run with
SCALE = 1 ``only`` (Table 4 alone) gives J1 = J2 at the printed row 1, and SCALE = 166.2870 / J1
refits it (0.857179 on the current main). Writes /tmp/f11/pn_<SCALE>.json and prints Table 4.
"""
import json, sys, time
from replicate.io.tables import jsonable
from replicate.forbes2011.twolink import table4, decoupled, full_order, ordering
opts = {"weights_family": "position_noise", "weight_scale": float(sys.argv[1])}
out = {}
for name, mod in (("table4", table4), ("twolink_decoupled", decoupled), ("twolink_full_order", full_order)):
    if len(sys.argv) > 2 and name != "table4":
        continue
    t = time.time()
    r = mod.compute(opts, "data/forbes2011")
    out[name] = jsonable(dict(r.values))
    print(name, round(time.time() - t, 1), "s", flush=True)
if len(out) == 3:
    out["twolink_ordering"] = jsonable(dict(ordering.compute({}, "data/forbes2011", out).values))
import os
os.makedirs("/tmp/f11", exist_ok=True)
json.dump(out, open(f"/tmp/f11/pn_{sys.argv[1]}.json", "w"))
t4 = out["table4"]
print("J2_at_published", t4["J2_at_published"], "J2_optimized", t4["J2_optimized"], "chain", t4["J2_optimized_chain"])
print("Kp_optimized", t4["Kp_optimized"][-1])
