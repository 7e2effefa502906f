id: syn-3071
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.024591389151339633, volume: 0.0025156273822228995,
  height: 0.9197530864197532}
- {id: 1, label: ARM_B, length: 0.14227574615261973, volume: 0.09101997255679219,
  height: 0.8705694942254083}
- {id: 2, label: UNLABELED, length: 0.01735555065001958, volume: 0.0010672358591248664,
  height: 0.9135802469135803}
- {id: 3, label: LEG_B, length: 0.21386782503285942, volume: 0.23410580881231893,
  height: 0.27195517030032396}
- {id: 4, label: BODY, length: 0.053905469367841616, volume: 0.03750571733495959,
  height: 0.7728395061728397}
- {id: 5, label: LOWBODY, length: 0.06667096914085256, volume: 0.17693245921634396,
  height: 0.6669087388041637}
- {id: 6, label: HEAD, length: 0.07391375723636463, volume: 0.11701478883976216, height: 0.8943758573388204}
- {id: 7, label: LEG_A, length: 0.22252252678547882, volume: 0.2463790211922549, height: 0.26724279835390946}
- {id: 8, label: ARM_A, length: 0.14261278641694228, volume: 0.08995273669766733,
  height: 0.8709677419354839}
- {id: 9, label: UNLABELED, length: 0.01735555065001957, volume: 0.0009910047263302333,
  height: 0.9135802469135803}
- {id: 10, label: UNLABELED, length: 0.02492842941566222, volume: 0.0025156273822228995,
  height: 0.9197530864197532}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 8]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
