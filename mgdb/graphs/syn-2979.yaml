id: syn-2979
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22890204400169362, volume: 0.23615982919017842,
  height: 0.39902467010900744}
- {id: 1, label: BODY, length: 0.07823847158122298, volume: 0.1884245844136038, height: 0.6686746987951807}
- {id: 2, label: LEG_A, length: 0.23728792376023494, volume: 0.2425651974988562, height: 0.29469879518072284}
- {id: 3, label: ARM_B, length: 0.16610337152271845, volume: 0.10530730517004729,
  height: 0.9170800850460668}
- {id: 4, label: UNLABELED, length: 0.011064994056669648, volume: 0.004727771846881196,
  height: 0.7710843373493976}
- {id: 5, label: HEAD, length: 0.09072873113730769, volume: 0.12414213817294495, height: 0.891566265060241}
- {id: 6, label: ARM_A, length: 0.18767446394015277, volume: 0.09867317370748818,
  height: 0.6613480950830349}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
