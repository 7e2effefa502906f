id: syn-3174
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+rest
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.1511508980577859, volume: 0.09594835262689225, height: 0.7591009813232035}
- {id: 1, label: BODY, length: 0.08646239811184954, volume: 0.19983674680914215, height: 0.6728395061728395}
- {id: 2, label: LEG_B, length: 0.25664632522510056, volume: 0.24161472246957552,
  height: 0.26724279835390946}
- {id: 3, label: UNLABELED, length: 0.013011567045683589, volume: 0.005565449688334816,
  height: 0.7928669410150894}
- {id: 4, label: HEAD, length: 0.07947444229785809, volume: 0.11895221133867616, height: 0.9012345679012346}
- {id: 5, label: ARM_A, length: 0.16339241049653003, volume: 0.10344315820718314,
  height: 0.6901234567901234}
- {id: 6, label: LEG_A, length: 0.24986195876519243, volume: 0.23463935886019585,
  height: 0.27195517030032396}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
