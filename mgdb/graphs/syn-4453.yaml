id: syn-4453
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.2048342386261735, volume: 0.10236018471010774, height: 0.7839176829268293}
- {id: 1, label: BODY_LEGS, length: 0.20353175923799582, volume: 0.5307850179579272,
  height: 0.5792682926829268}
- {id: 2, label: LEG_B, length: 0.16655792952412993, volume: 0.08645459209851206,
  height: 0.17682926829268292}
- {id: 3, label: BODY, length: 0.015881909462308465, volume: 0.011544381734222679,
  height: 0.8184281842818428}
- {id: 4, label: HEAD, length: 0.07400873533551429, volume: 0.10171883016931758, height: 0.920150987224158}
- {id: 5, label: LEG_A, length: 0.1473061480172914, volume: 0.08401744484350948, height: 0.20121951219512196}
- {id: 6, label: ARM_A, length: 0.18787927979658664, volume: 0.08311954848640328,
  height: 0.7601626016260162}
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
