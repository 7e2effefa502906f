id: syn-2731
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1817433598888056, volume: 0.11436481737834095, height: 0.9125850340136055}
- {id: 1, label: LEG_B, length: 0.23683730409094708, volume: 0.2493877116388031, height: 0.28579527048914805}
- {id: 2, label: BODY, length: 0.0771194336915004, volume: 0.18262165903524652, height: 0.6788048552754437}
- {id: 3, label: HEAD, length: 0.06946423225754497, volume: 0.07975721435416888, height: 0.8861607142857143}
- {id: 4, label: LEG_A, length: 0.24303613457132361, volume: 0.2551378979874348, height: 0.271596459096459}
- {id: 5, label: ARM_A, length: 0.19179953549987847, volume: 0.11873069960600574,
  height: 0.9054054054054056}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
