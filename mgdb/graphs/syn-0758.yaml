id: syn-0758
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.19394898088977783, volume: 0.13971880492091387,
  height: 0.5119617224880382}
- {id: 1, label: LEG_B, length: 0.06027108993460727, volume: 0.10962214411247805,
  height: 0.36939571150097467}
- {id: 2, label: LEG_A, length: 0.17323831911012091, volume: 0.11368629173989456,
  height: 0.16560798548094374}
- {id: 3, label: HEAD, length: 0.07806311554811908, volume: 0.11478471001757469, height: 0.7496626180836707}
- {id: 4, label: LOWBODY, length: 0.07692558537522777, volume: 0.1912346221441125,
  height: 0.5260233918128654}
- {id: 5, label: BODY, length: 0.019751480327523125, volume: 0.021199472759226713,
  height: 0.6403508771929823}
- {id: 6, label: ARM_A, length: 0.16038478899192568, volume: 0.07897627416520211,
  height: 0.8353576248313089}
- {id: 7, label: LEG_A, length: 0.23741663982269834, volume: 0.23077768014059757,
  height: 0.21651690201112536}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
