id: syn-2507
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.1864973073897422, volume: 0.10907583295642997, height: 0.8797313797313799}
- {id: 1, label: LEG_B, length: 0.2417575012938098, volume: 0.23737373737373738, height: 0.2756410256410256}
- {id: 2, label: BODY, length: 0.0719826710241129, volume: 0.18159203980099503, height: 0.6479700854700854}
- {id: 3, label: UNLABELED, length: 0.014799225293922295, volume: 0.006708879843208201,
  height: 0.7678062678062677}
- {id: 4, label: HEAD_UPARM, length: 0.2414611162337233, volume: 0.2268958239107493,
  height: 0.8971571906354514}
- {id: 5, label: LEG_A, length: 0.24350217876468944, volume: 0.23835368611488014,
  height: 0.26050190943807955}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
