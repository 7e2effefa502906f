id: syn-3223
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+lunge_l+lunge_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: lunge_l
  left_arm_pose: lunge_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.15641733382091058, volume: 0.103542441022529, height: 0.6865736704446382}
- {id: 1, label: LEG_B, length: 0.2515145033724071, volume: 0.2579837669726162, height: 0.25955955955955956}
- {id: 2, label: BODY, length: 0.07544466251546837, volume: 0.18683152544944243, height: 0.6489136195018549}
- {id: 3, label: HEAD, length: 0.08033600119305197, volume: 0.12068573162406127, height: 0.8910969793322733}
- {id: 4, label: ARM_A, length: 0.18200270728723894, volume: 0.09671546688917546,
  height: 0.8664092664092664}
- {id: 5, label: LEG_A, length: 0.2262159964772397, volume: 0.23355837062884016, height: 0.2703681942812379}
- {id: 6, label: UNLABELED, length: 0.01341020381373251, volume: 0.0004551316088902374,
  height: 0.9189189189189189}
- {id: 7, label: UNLABELED, length: 0.014658591519950902, volume: 0.0002275658044451187,
  height: 0.9087837837837837}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 7]
- [6, 7]
