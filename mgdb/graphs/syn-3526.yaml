id: syn-3526
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r+a_pose+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
  left_arm_pose: a_pose
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.18331968419272357, volume: 0.11673221308544869,
  height: 0.6793054571226083}
- {id: 1, label: LEG_B, length: 0.24202984837034822, volume: 0.24091288285067336,
  height: 0.3981507425049033}
- {id: 2, label: LOWBODY, length: 0.07196435989889371, volume: 0.17024192587295914,
  height: 0.6626506024096385}
- {id: 3, label: BODY, length: 0.020712886523609645, volume: 0.01686330592301275,
  height: 0.7781124497991969}
- {id: 4, label: LEG_A, length: 0.25202052253566387, volume: 0.24007865570253845,
  height: 0.2664776754075124}
- {id: 5, label: HEAD, length: 0.08454315931298044, volume: 0.12167798832081994, height: 0.9031419796834397}
- {id: 6, label: ARM_A, length: 0.14540953916578056, volume: 0.09349302824454774,
  height: 0.7559468643805993}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
