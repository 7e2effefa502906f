id: syn-4478
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1635
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1635
nodes:
- {id: 0, label: ARM_A, length: 0.1556191544650811, volume: 0.09002476123098693, height: 0.6942355889724311}
- {id: 1, label: BODY_LEGS, length: 0.2154744970018339, volume: 0.4018394057304564,
  height: 0.5464638157894737}
- {id: 2, label: HEAD_UPARM, length: 0.12818855873339652, volume: 0.20428015564202337,
  height: 0.8874269005847951}
- {id: 3, label: LEG_A, length: 0.1975644511724512, volume: 0.1016979129819597, height: 0.16622807017543859}
- {id: 4, label: ARM_B, length: 0.11219772444039257, volume: 0.10603112840466927,
  height: 0.7026315789473683}
- {id: 5, label: LEG_B, length: 0.19095561418684465, volume: 0.0961266360099045, height: 0.1606170598911071}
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
