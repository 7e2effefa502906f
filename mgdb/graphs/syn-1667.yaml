id: syn-1667
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.18261964690200005, volume: 0.08864118895966029,
  height: 0.6418294714523702}
- {id: 1, label: BODY, length: 0.07265175544727345, volume: 0.2022292993630573, height: 0.6282276995305164}
- {id: 2, label: HEAD, length: 0.08401333587477512, volume: 0.11358811040339703, height: 0.8862192764429717}
- {id: 3, label: LEG_B, length: 0.24420162427808553, volume: 0.24800955414012738,
  height: 0.25960307298335467}
- {id: 4, label: ARM_A, length: 0.18893728133160392, volume: 0.15193736730360935,
  height: 0.6921325935410443}
- {id: 5, label: UNLABELED, length: 0.014309971374454812, volume: 0.006900212314225053,
  height: 0.5070422535211269}
- {id: 6, label: LEG_A, length: 0.21326638479180718, volume: 0.18869426751592358,
  height: 0.2700103057368602}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
