id: syn-2487
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l+upper_arm_on_body_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.1117801144851407, volume: 0.07955307262569832,
  height: 0.6099071207430341}
- {id: 1, label: LOWBODY, length: 0.0846280639645972, volume: 0.049981378026070764,
  height: 0.7166666666666665}
- {id: 2, label: ARM_B, length: 0.07914845605385583, volume: 0.06189944134078212,
  height: 0.7862745098039216}
- {id: 3, label: LEG_B, length: 0.21581154485880474, volume: 0.21169459962756051,
  height: 0.272875816993464}
- {id: 4, label: UNLABELED, length: 0.014930533552029153, volume: 0.006108007448789572,
  height: 0.7598039215686276}
- {id: 5, label: LOWBODY, length: 0.07171681454651094, volume: 0.10182495344506516,
  height: 0.6239495798319328}
- {id: 6, label: BODY, length: 0.017870705357048218, volume: 0.011024208566108007,
  height: 0.7426470588235294}
- {id: 7, label: HEAD_UPARM, length: 0.08776860361926463, volume: 0.16625698324022348,
  height: 0.8823529411764707}
- {id: 8, label: LEG_A, length: 0.23014682977081755, volume: 0.23471135940409682,
  height: 0.26076040172166426}
- {id: 9, label: ARM_A, length: 0.08619833379193095, volume: 0.07694599627560521,
  height: 0.6819852941176471}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 8]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 8]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 8]
- [5, 9]
- [6, 7]
- [6, 9]
