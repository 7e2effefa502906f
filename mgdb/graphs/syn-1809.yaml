id: syn-1809
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.19493153023293008, volume: 0.10463790153963125,
  height: 0.8286479250334672}
- {id: 1, label: LEG_B, length: 0.21426392158840046, volume: 0.23569663562060444,
  height: 0.2651632169704458}
- {id: 2, label: BODY, length: 0.08066260489525617, volume: 0.1959703478426155, height: 0.6026458776281598}
- {id: 3, label: HEAD, length: 0.07566805113505588, volume: 0.11746816194639802, height: 0.8125}
- {id: 4, label: LEG_A, length: 0.26400197178815854, volume: 0.24006842805550277,
  height: 0.23233358967786033}
- {id: 5, label: ARM_A, length: 0.17047192036019881, volume: 0.10615852499524805,
  height: 0.6651433319484837}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
