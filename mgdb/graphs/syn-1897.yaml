id: syn-1897
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_r+t_pose+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_r
  left_arm_pose: t_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1928198783028022, volume: 0.09744424236622953, height: 0.8752941176470587}
- {id: 1, label: LEG_B, length: 0.26521023147183853, volume: 0.2437063271752656, height: 0.25711583924349873}
- {id: 2, label: BODY, length: 0.08102247233056016, volume: 0.19756868000382882, height: 0.6669281045751635}
- {id: 3, label: HEAD, length: 0.07798884561590616, volume: 0.11812003445965348, height: 0.8991666666666666}
- {id: 4, label: ARM_A, length: 0.16727550254529178, volume: 0.1081650234517086, height: 0.8431372549019609}
- {id: 5, label: LEG_A, length: 0.21568306973360105, volume: 0.23499569254331384,
  height: 0.2934472934472933}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
