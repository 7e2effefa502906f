id: syn-1999
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l+kick_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
  left_arm_pose: kick_r
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1960150760152327, volume: 0.09976042165788214, height: 0.8996296296296299}
- {id: 1, label: LEG_B, length: 0.2091936552191107, volume: 0.23766171538092956, height: 0.2934472934472933}
- {id: 2, label: BODY, length: 0.07793927433995808, volume: 0.19779587925251557, height: 0.6669281045751635}
- {id: 3, label: HEAD, length: 0.07502108808918792, volume: 0.11662673694298036, height: 0.8991666666666666}
- {id: 4, label: LEG_A, length: 0.25775472162555274, volume: 0.24245328222328702,
  height: 0.25711583924349873}
- {id: 5, label: ARM_A, length: 0.18407618471095785, volume: 0.10570196454240538,
  height: 0.7988571428571428}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
