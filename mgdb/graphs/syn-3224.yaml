id: syn-3224
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+legs_together+lunge_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: legs_together
  left_arm_pose: lunge_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.22556878685724366, volume: 0.09891426432047921,
  height: 0.756859756097561}
- {id: 1, label: HEAD, length: 0.10597905882902862, volume: 0.11276675402470984, height: 0.9017216642754663}
- {id: 2, label: BODY_LEGS, length: 0.38644187776082783, volume: 0.6931486334706103,
  height: 0.37877684746996726}
- {id: 3, label: ARM_A, length: 0.22661209545454095, volume: 0.09262448521153127,
  height: 0.87051649928264}
- {id: 4, label: UNLABELED, length: 0.021756178507332413, volume: 0.0006739049045301385,
  height: 0.9146341463414634}
- {id: 5, label: UNLABELED, length: 0.03364200259102659, volume: 0.0018719580681392737,
  height: 0.9166666666666667}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
