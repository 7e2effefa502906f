id: syn-2524
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r+hands_on_hips+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
  left_arm_pose: hands_on_hips
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1882755321247321, volume: 0.10965666841199792, height: 0.800986842105263}
- {id: 1, label: BODY, length: 0.08107664165495608, volume: 0.17114219462936647, height: 0.665296052631579}
- {id: 2, label: HEAD, length: 0.08045114159167148, volume: 0.12154985414017505, height: 0.9000822368421053}
- {id: 3, label: LEG_B, length: 0.23819967966002398, volume: 0.24280050863938968,
  height: 0.2731633771929825}
- {id: 4, label: LEG_A, length: 0.2263333558580462, volume: 0.19410576707307955, height: 0.27646878824969395}
- {id: 5, label: ARM_A, length: 0.18566364911057015, volume: 0.1607450071059915, height: 0.7244582043343653}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
