id: syn-3113
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19096178722805346, volume: 0.16159425708517158,
  height: 0.7085835835835835}
- {id: 1, label: LEG_B, length: 0.23246391505873673, volume: 0.20257234726688103,
  height: 0.24753823591032892}
- {id: 2, label: UNLABELED, length: 0.014785705897776018, volume: 0.007178643535481941,
  height: 0.5255255255255254}
- {id: 3, label: BODY, length: 0.0709776418142799, volume: 0.15478950123382934, height: 0.6494435612082671}
- {id: 4, label: HEAD, length: 0.0754169626173722, volume: 0.11463396395722725, height: 0.8910969793322733}
- {id: 5, label: LOWBODY, length: 0.017439850975939416, volume: 0.012413071113437523,
  height: 0.5236486486486486}
- {id: 6, label: ARM_A, length: 0.19100725467161583, volume: 0.16114559186420396,
  height: 0.7083333333333334}
- {id: 7, label: LEG_A, length: 0.20694688173622647, volume: 0.18567262394376727,
  height: 0.2592137592137593}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
