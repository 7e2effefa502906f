id: syn-1933
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l+arm_raised_l+rest
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
  left_arm_pose: arm_raised_l
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.022240628822161535, volume: 0.000666920731707317,
  height: 0.5009057971014492}
- {id: 1, label: ARM_B, length: 0.16278426619992464, volume: 0.1056592987804878, height: 0.605848861283644}
- {id: 2, label: LEG_B, length: 0.20496159567795144, volume: 0.23637576219512196,
  height: 0.23922333704942392}
- {id: 3, label: BODY, length: 0.07726674459805326, volume: 0.19655106707317072, height: 0.5436913895993181}
- {id: 4, label: HEAD, length: 0.07230948688046533, volume: 0.11756859756097561, height: 0.733016304347826}
- {id: 5, label: LEG_A, length: 0.2525402550214308, volume: 0.2399009146341463, height: 0.20960530373111314}
- {id: 6, label: ARM_A, length: 0.18232442528209672, volume: 0.1018483231707317, height: 0.8046772068511199}
- {id: 7, label: UNLABELED, length: 0.025572597517916212, volume: 0.0014291158536585366,
  height: 0.9869565217391305}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
