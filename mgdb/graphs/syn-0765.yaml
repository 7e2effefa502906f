id: syn-0765
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.09325955283195321, volume: 0.06072695035460992,
  height: 0.4865497076023392}
- {id: 1, label: LOWBODY, length: 0.06240628381077641, volume: 0.035460992907801414,
  height: 0.589712918660287}
- {id: 2, label: ARM_B, length: 0.0628186570777826, volume: 0.05352393617021276, height: 0.6279904306220094}
- {id: 3, label: UNLABELED, length: 0.010329893931667833, volume: 0.006759751773049645,
  height: 0.6271929824561404}
- {id: 4, label: LOWBODY, length: 0.07728879632079279, volume: 0.17165336879432622,
  height: 0.5322681704260651}
- {id: 5, label: BODY, length: 0.02457424976367215, volume: 0.027925531914893616,
  height: 0.6412280701754385}
- {id: 6, label: LEG_B, length: 0.1936677895128676, volume: 0.17774822695035458, height: 0.19375644994840036}
- {id: 7, label: HEAD, length: 0.07320837920740471, volume: 0.11225620567375887, height: 0.7496626180836707}
- {id: 8, label: LOWARM_B, length: 0.02374120069050287, volume: 0.0263741134751773,
  height: 0.4144736842105262}
- {id: 9, label: ARM_A, length: 0.1504104770758588, volume: 0.08000886524822694, height: 0.8353576248313089}
- {id: 10, label: LEG_A, length: 0.22829471977672108, volume: 0.24756205673758863,
  height: 0.2219089390142021}
edges:
- [0, 1]
- [0, 2]
- [0, 6]
- [0, 8]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 8]
- [4, 10]
- [5, 7]
- [5, 9]
- [6, 8]
- [7, 9]
- [8, 10]
