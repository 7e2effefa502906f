id: syn-1782
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 2
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.25609169396743736, volume: 0.23552338530066816,
  height: 0.31096563011456624}
- {id: 1, label: BODY, length: 0.0671325581433483, volume: 0.16768745360059392, height: 0.7692307692307692}
- {id: 2, label: LEG_A, length: 0.2544064662563003, volume: 0.24109131403118042, height: 0.3170568561872909}
- {id: 3, label: ARM_A, length: 0.20382688868635165, volume: 0.14096139569413513,
  height: 0.9324009324009322}
- {id: 4, label: HEAD_UPARM, length: 0.21854239294656225, volume: 0.21473645137342245,
  height: 0.9546777546777548}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
