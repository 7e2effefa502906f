id: syn-2380
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_r+walk_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_r
  left_arm_pose: walk_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.014753895489285454, volume: 0.0005259203606311044,
  height: 0.9111842105263156}
- {id: 1, label: UNLABELED, length: 0.01837058351942481, volume: 0.0018031555221637867,
  height: 0.9122807017543858}
- {id: 2, label: ARM_B, length: 0.1480874184913801, volume: 0.10901577761081893, height: 0.8653962492437993}
- {id: 3, label: UNLABELED, length: 0.01349739129360015, volume: 0.0003756574004507889,
  height: 0.9210526315789473}
- {id: 4, label: UNLABELED, length: 0.021277944228869042, volume: 0.0010518407212622089,
  height: 0.9155701754385964}
- {id: 5, label: LEG_B, length: 0.2282991426979998, volume: 0.2373403456048084, height: 0.26717058603956695}
- {id: 6, label: LOWBODY, length: 0.07693100140817859, volume: 0.20030052592036063,
  height: 0.6639254385964913}
- {id: 7, label: BODY, length: 0.018028911787082446, volume: 0.019008264462809916,
  height: 0.7828947368421052}
- {id: 8, label: HEAD, length: 0.07654999745496538, volume: 0.12637114951164538, height: 0.9013157894736841}
- {id: 9, label: LEG_A, length: 0.22136239964854856, volume: 0.2218632607062359, height: 0.2764177886576906}
- {id: 10, label: ARM_A, length: 0.12177091398795002, volume: 0.07866265965439519,
  height: 0.700109649122807}
- {id: 11, label: UNLABELED, length: 0.018028911787082453, volume: 0.0007513148009015778,
  height: 0.5328947368421052}
- {id: 12, label: UNLABELED, length: 0.023041488205633103, volume: 0.002930127723516153,
  height: 0.5197368421052632}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [2, 7]
- [5, 6]
- [5, 9]
- [6, 7]
- [6, 9]
- [7, 8]
- [7, 10]
- [8, 10]
- [10, 11]
- [10, 12]
- [11, 12]
