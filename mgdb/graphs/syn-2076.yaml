id: syn-2076
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.26039703890464105, volume: 0.2285147017112603,
  height: 0.8798321845969433}
- {id: 1, label: BODY, length: 0.08262434506679182, volume: 0.179635057199584, height: 0.6139964788732394}
- {id: 2, label: LEG_B, length: 0.24137245685283285, volume: 0.2525290725158363, height: 0.25417622011136587}
- {id: 3, label: UNLABELED, length: 0.013211997117980356, volume: 0.006807223220194763,
  height: 0.4929577464788734}
- {id: 4, label: ARM_A, length: 0.1897992946750215, volume: 0.14834073934007755, height: 0.6758362676056336}
- {id: 5, label: LEG_A, length: 0.21259486738273262, volume: 0.18417320601304718,
  height: 0.2538732394366197}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
