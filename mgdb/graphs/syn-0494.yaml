id: syn-0494
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 1
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_ARM, length: 0.1174981222229213, volume: 0.2381163434903047,
  height: 0.6646689497716894}
- {id: 1, label: ARM_A, length: 0.07565181440007053, volume: 0.07889196675900276,
  height: 0.778285134449518}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.1309957189446722, volume: 0.21828254847645429,
  height: 0.8959918822932521}
- {id: 3, label: LEG_B, length: 0.34730758125289196, volume: 0.2385595567867036, height: 0.2680572851805728}
- {id: 4, label: LEG_A, length: 0.32854676317944403, volume: 0.2261495844875346, height: 0.2680572851805728}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
