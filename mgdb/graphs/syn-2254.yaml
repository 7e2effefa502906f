id: syn-2254
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17461956077944213, volume: 0.09753860266014372,
  height: 0.5662364130434783}
- {id: 1, label: BODY, length: 0.08033447029534993, volume: 0.18598073689038372, height: 0.5437198067632849}
- {id: 2, label: HEAD, length: 0.08374816639292153, volume: 0.12719767619630026, height: 0.727621483375959}
- {id: 3, label: ARM_A, length: 0.1785212004560163, volume: 0.11695459409876167, height: 0.79923273657289}
- {id: 4, label: LEG_B, length: 0.22300098742484814, volume: 0.22595933343525454,
  height: 0.22834512976070093}
- {id: 5, label: LEG_A, length: 0.22948514985591495, volume: 0.2446109157621159, height: 0.2207061362935553}
- {id: 6, label: UNLABELED, length: 0.03029046479550689, volume: 0.001758140957040208,
  height: 0.9891304347826086}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 6]
- [4, 5]
