id: syn-2107
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18749943358337925, volume: 0.12254371035123007,
  height: 0.8076311605723369}
- {id: 1, label: BODY, length: 0.07157115535706814, volume: 0.1664087884883181, height: 0.6833976833976834}
- {id: 2, label: HEAD, length: 0.0791616416944167, volume: 0.12687606374748567, height: 0.897804054054054}
- {id: 3, label: LEG_B, length: 0.24125692720085812, volume: 0.23332817576976633,
  height: 0.27927927927927926}
- {id: 4, label: ARM_A, length: 0.1863591966928927, volume: 0.09747795141575119, height: 0.8040540540540541}
- {id: 5, label: LEG_A, length: 0.23415164547138517, volume: 0.2533653102274485, height: 0.2908220720720721}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
