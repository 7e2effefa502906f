id: syn-1956
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.16357608128908915, volume: 0.10157286336933866,
  height: 0.8498854087089381}
- {id: 1, label: LEG_B, length: 0.20723845751771716, volume: 0.23621375781694146,
  height: 0.4571805006587616}
- {id: 2, label: BODY, length: 0.01754207858916076, volume: 0.01430737161265871, height: 0.7629870129870129}
- {id: 3, label: LOWBODY, length: 0.0459610846973047, volume: 0.09361379571726361,
  height: 0.6419913419913419}
- {id: 4, label: HEAD, length: 0.07062182769095422, volume: 0.12687132840629145, height: 0.9017857142857142}
- {id: 5, label: LOWBODY, length: 0.04223481610980291, volume: 0.04244836081106689,
  height: 0.6870129870129872}
- {id: 6, label: LOWBODY, length: 0.016004350644337938, volume: 0.021982186848588214,
  height: 0.7207792207792206}
- {id: 7, label: LOWBODY, length: 0.07072037097629369, volume: 0.02776198597688081,
  height: 0.7366522366522366}
- {id: 8, label: ARM_A, length: 0.06822398499252438, volume: 0.07655865074853137,
  height: 0.7728937728937729}
- {id: 9, label: LEG_A, length: 0.22662583259252597, volume: 0.24635209399279895,
  height: 0.25748917748917755}
- {id: 10, label: LOWARM_A, length: 0.07125111490028917, volume: 0.012317604699639948,
  height: 0.610966810966811}
edges:
- [0, 2]
- [0, 4]
- [0, 8]
- [1, 3]
- [1, 9]
- [2, 4]
- [2, 6]
- [2, 7]
- [2, 8]
- [3, 5]
- [3, 6]
- [3, 9]
- [4, 8]
- [5, 6]
- [6, 7]
- [7, 8]
- [7, 10]
- [8, 10]
