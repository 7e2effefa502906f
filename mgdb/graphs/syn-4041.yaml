id: syn-4041
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1500
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1500
nodes:
- {id: 0, label: ARM_B, length: 0.19760476449028236, volume: 0.10516443666374892,
  height: 0.8119769119769119}
- {id: 1, label: LEG_B, length: 0.21221271894659458, volume: 0.17356508690759034,
  height: 0.22105263157894744}
- {id: 2, label: BODY_LEGS, length: 0.12450829791523012, volume: 0.34838064274102787,
  height: 0.497420634920635}
- {id: 3, label: BODY, length: 0.025263209278720472, volume: 0.03451294235338252,
  height: 0.694047619047619}
- {id: 4, label: HEAD, length: 0.07729661528198514, volume: 0.10166312367137678, height: 0.8210884353741497}
- {id: 5, label: LEG_A, length: 0.21782089571278868, volume: 0.16693760160060025,
  height: 0.21465201465201467}
- {id: 6, label: ARM_A, length: 0.14529349837439864, volume: 0.06977616606227337,
  height: 0.6557539682539683}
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
