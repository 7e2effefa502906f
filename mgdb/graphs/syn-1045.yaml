id: syn-1045
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_C, length: 0.25983354479175236, volume: 0.2051346589478983, height: 0.7895622895622895}
- {id: 1, label: LOWBODY, length: 0.05309916412883092, volume: 0.058729759207987245,
  height: 0.6681818181818181}
- {id: 2, label: BODY, length: 0.04849984220626484, volume: 0.03540565483681517, height: 0.8712121212121213}
- {id: 3, label: LOWBODY, length: 0.03610914317223959, volume: 0.07206980451380149,
  height: 0.6136363636363636}
- {id: 4, label: LOWBODY, length: 0.04305611462112825, volume: 0.046312610118298514,
  height: 0.7289562289562289}
- {id: 5, label: LOWBODY, length: 0.019337670482913873, volume: 0.010823055625471934,
  height: 0.837121212121212}
- {id: 6, label: HEAD, length: 0.046685266344552674, volume: 0.10487457001426294,
  height: 0.9318181818181818}
- {id: 7, label: LEG_B, length: 0.2566234025002286, volume: 0.24943367732192295, height: 0.27813852813852813}
- {id: 8, label: LEG_A, length: 0.23675585175208888, volume: 0.21721620941354142,
  height: 0.28713968957871394}
edges:
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [5, 6]
- [7, 8]
