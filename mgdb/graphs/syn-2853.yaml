id: syn-2853
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+kick_r+kick_r+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: kick_r
  left_arm_pose: kick_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.24949624954840213, volume: 0.21117484597408112,
  height: 0.8957324106113034}
- {id: 1, label: BODY, length: 0.0822770382657641, volume: 0.1968345018058211, height: 0.6653594771241831}
- {id: 2, label: LEG_B, length: 0.23021253925323842, volume: 0.25058423624389203,
  height: 0.3979084967320261}
- {id: 3, label: LEG_A, length: 0.24825413780777844, volume: 0.24569789674952197,
  height: 0.26104328523862375}
- {id: 4, label: ARM_A, length: 0.189760035124817, volume: 0.09570851922668365, height: 0.7776470588235294}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
