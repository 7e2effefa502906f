id: syn-2269
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.19102683674173465, volume: 0.10799249530956848,
  height: 0.73859649122807}
- {id: 1, label: LEG_B, length: 0.2683718053411528, volume: 0.2511069418386492, height: 0.28289473684210525}
- {id: 2, label: BODY, length: 0.017723956615327146, volume: 0.022664165103189495,
  height: 0.756578947368421}
- {id: 3, label: HEAD_UPARM, length: 0.09359747666393636, volume: 0.16585365853658535,
  height: 0.888157894736842}
- {id: 4, label: LOWBODY, length: 0.06932632481475198, volume: 0.13170731707317074,
  height: 0.6513157894736842}
- {id: 5, label: LEG_A, length: 0.27030854873108795, volume: 0.2324202626641651, height: 0.2673572228443448}
- {id: 6, label: ARM_A, length: 0.08964505109200895, volume: 0.08825515947467168,
  height: 0.7171052631578948}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
