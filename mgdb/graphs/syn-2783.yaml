id: syn-2783
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l+arms_forward+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
  left_arm_pose: arms_forward
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.14637339195001425, volume: 0.0920265419340803, height: 0.7695473251028808}
- {id: 1, label: LEG_B, length: 0.2562639717326347, volume: 0.25519416947677587, height: 0.29638028050726467}
- {id: 2, label: BODY, length: 0.012917351969703719, volume: 0.012074404438159471,
  height: 0.8024691358024693}
- {id: 3, label: HEAD, length: 0.07479336256341267, volume: 0.1095398672903296, height: 0.9074074074074074}
- {id: 4, label: LOWBODY, length: 0.07256414667860592, volume: 0.17491569672576965,
  height: 0.6970164609053499}
- {id: 5, label: ARM_A, length: 0.17411651152513288, volume: 0.09572500815838139,
  height: 0.8571428571428571}
- {id: 6, label: LEG_A, length: 0.2629712635804959, volume: 0.26052431197650394, height: 0.2816555872111427}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
