id: syn-1826
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16289991730189443, volume: 0.09929962582749688,
  height: 0.8043478260869567}
- {id: 1, label: BODY, length: 0.08560835279330517, volume: 0.19466564328888036, height: 0.6313405797101449}
- {id: 2, label: HEAD, length: 0.08575308881784371, volume: 0.12270939268924494, height: 0.8832054560954818}
- {id: 3, label: LEG_B, length: 0.2595713499758404, volume: 0.2559723687997697, height: 0.2615436467812605}
- {id: 4, label: ARM_A, length: 0.16333514109493338, volume: 0.09709296747577473,
  height: 0.8043478260869567}
- {id: 5, label: LEG_A, length: 0.242832150016183, volume: 0.23026000191883333, height: 0.2732919254658385}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
