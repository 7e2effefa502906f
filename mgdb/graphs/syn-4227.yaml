id: syn-4227
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 780
nodes:
- {id: 0, label: ARM_B, length: 0.14208615195933066, volume: 0.10658865428644111,
  height: 0.6554157131960335}
- {id: 1, label: LOWBODY, length: 0.0883762974151439, volume: 0.18913762401424575,
  height: 0.6584795321637427}
- {id: 2, label: LEG_B, length: 0.25704608026665227, volume: 0.2177562961078606, height: 0.28289473684210525}
- {id: 3, label: BODY, length: 0.018731168792891197, volume: 0.013864156703128976,
  height: 0.7763157894736842}
- {id: 4, label: HEAD, length: 0.09165030079771215, volume: 0.15136097685067415, height: 0.9007675438596491}
- {id: 5, label: LEG_A, length: 0.26626300260624225, volume: 0.21902823708979904,
  height: 0.3073308270676692}
- {id: 6, label: ARM_A, length: 0.13584699816202758, volume: 0.10226405494785043,
  height: 0.6569412662090006}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
