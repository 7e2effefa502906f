id: syn-4172
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 990
nodes:
- {id: 0, label: LEG_A, length: 0.029600709071897106, volume: 0.01676829268292683,
  height: 0.16228070175438597}
- {id: 1, label: LEG_B, length: 0.17455966423640376, volume: 0.18508638211382114,
  height: 0.356203007518797}
- {id: 2, label: UNLABELED, length: 0.030167273292800324, volume: 0.009781504065040652,
  height: 0.1675438596491228}
- {id: 3, label: ARM_A, length: 0.15697279426804664, volume: 0.07736280487804878,
  height: 0.7409031838856399}
- {id: 4, label: LEG_A, length: 0.08689602075447524, volume: 0.034806910569105697,
  height: 0.06716008771929824}
- {id: 5, label: LEG_B, length: 0.13895256468250852, volume: 0.16120426829268295,
  height: 0.3419428200129954}
- {id: 6, label: BODY, length: 0.022807732798070596, volume: 0.027693089430894314,
  height: 0.7903508771929825}
- {id: 7, label: HEAD, length: 0.07362856734635749, volume: 0.10213414634146342, height: 0.9195906432748536}
- {id: 8, label: LOWBODY, length: 0.10726031864624057, volume: 0.27210365853658536,
  height: 0.638157894736842}
- {id: 9, label: ARM_B, length: 0.17915435490319973, volume: 0.1130589430894309, height: 0.7295825771324863}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 8]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [5, 8]
- [6, 7]
- [6, 8]
- [6, 9]
- [8, 9]
