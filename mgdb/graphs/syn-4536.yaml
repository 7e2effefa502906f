id: syn-4536
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 375
nodes:
- {id: 0, label: LEG_A, length: 0.07317988279249471, volume: 0.07899461400359066,
  height: 0.258309591642925}
- {id: 1, label: LEG_A, length: 0.04476593648204215, volume: 0.012994784987603659,
  height: 0.20458553791887124}
- {id: 2, label: LEG_B, length: 0.09343343312297903, volume: 0.03975378302128751,
  height: 0.08932461873638348}
- {id: 3, label: ARM_A, length: 0.19344506567445496, volume: 0.11678208087543815,
  height: 0.8416399939033684}
- {id: 4, label: LEG_B, length: 0.04409483782849542, volume: 0.041805591177224925,
  height: 0.2777777777777778}
- {id: 5, label: BODY_LEGS, length: 0.16155042360022467, volume: 0.4188253398307258,
  height: 0.5002743484224966}
- {id: 6, label: LEG_A, length: 0.1252218164536605, volume: 0.065999829015987, height: 0.11169900058788945}
- {id: 7, label: BODY, length: 0.023926323693242352, volume: 0.02906728220911345,
  height: 0.7098765432098766}
- {id: 8, label: HEAD, length: 0.05421990791769712, volume: 0.10412926391382404, height: 0.7954732510288066}
- {id: 9, label: ARM_B, length: 0.18616237243470904, volume: 0.09164743096520475,
  height: 0.8515470202713}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
