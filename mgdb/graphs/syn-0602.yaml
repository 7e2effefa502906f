id: syn-0602
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18486435963725256, volume: 0.1083457015641055, height: 0.7610958904109589}
- {id: 1, label: ARM_A, length: 0.09435913984264878, volume: 0.2018495262016212, height: 0.684931506849315}
- {id: 2, label: HEAD_UPARM, length: 0.10845754067510156, volume: 0.1785591962552803,
  height: 0.8904109589041096}
- {id: 3, label: LEG_B, length: 0.34019253638543356, volume: 0.2837081858659664, height: 0.2762091137824993}
- {id: 4, label: LEG_A, length: 0.27212642345956345, volume: 0.22753739011302662,
  height: 0.45308219178082193}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
