id: syn-3800
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1500
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1500
nodes:
- {id: 0, label: ARM_A, length: 0.17148997880769087, volume: 0.12085028211520799,
  height: 0.7688644688644688}
- {id: 1, label: LEG_A, length: 0.2183355523508892, volume: 0.1718934523028474, height: 0.2195426195426195}
- {id: 2, label: BODY_LEGS, length: 0.11660240907496087, volume: 0.32095525521585094,
  height: 0.6233618233618232}
- {id: 3, label: BODY, length: 0.025030424800735578, volume: 0.022831649389843854,
  height: 0.7897435897435898}
- {id: 4, label: HEAD, length: 0.082357412569302, volume: 0.11192756856055636, height: 0.9043956043956044}
- {id: 5, label: LEG_B, length: 0.208447098883613, volume: 0.1610024931111403, height: 0.23340659340659348}
- {id: 6, label: ARM_B, length: 0.17773712351280846, volume: 0.0905392993045532, height: 0.7607427055702918}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
