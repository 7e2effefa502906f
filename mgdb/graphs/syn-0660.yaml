id: syn-0660
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+lunge_l+rest+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: lunge_l
  left_arm_pose: rest
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.217593850269311, volume: 0.1714729370008873, height: 0.6856617647058821}
- {id: 1, label: LEG_B, length: 0.22742478093711394, volume: 0.21040372670807453,
  height: 0.25084459459459457}
- {id: 2, label: BODY, length: 0.07228816941672733, volume: 0.15960514640638865, height: 0.6328124999999999}
- {id: 3, label: HEAD, length: 0.09063702924465977, volume: 0.12078527062999111, height: 0.8818359374999999}
- {id: 4, label: ARM_A, length: 0.15591526632436947, volume: 0.10314995563442769,
  height: 0.7285156249999999}
- {id: 5, label: LEG_A, length: 0.23614090380781858, volume: 0.23458296362023073,
  height: 0.2572408536585365}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
