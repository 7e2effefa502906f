id: syn-0526
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.21435351185351906, volume: 0.2531914893617022, height: 0.2525990903183886}
- {id: 1, label: ARM_B, length: 0.16954696394227137, volume: 0.0920212765957447, height: 0.8070175438596492}
- {id: 2, label: LOWBODY, length: 0.08911156169376519, volume: 0.06872340425531917,
  height: 0.5990497076023392}
- {id: 3, label: BODY, length: 0.06285808343862752, volume: 0.12840425531914898, height: 0.6218323586744641}
- {id: 4, label: HEAD, length: 0.07997401224965645, volume: 0.11031914893617024, height: 0.8760233918128657}
- {id: 5, label: LEG_A, length: 0.2141739698159597, volume: 0.2595744680851065, height: 0.2581002054686266}
- {id: 6, label: ARM_A, length: 0.16998189700620078, volume: 0.08776595744680854,
  height: 0.8070175438596492}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
