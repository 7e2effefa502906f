id: syn-4627
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 825
nodes:
- {id: 0, label: LEG_B, length: 0.19919402474610917, volume: 0.16603348811031376,
  height: 0.28225806451612906}
- {id: 1, label: BODY_LEGS, length: 0.09948194409884424, volume: 0.2523568312930913,
  height: 0.6481854838709677}
- {id: 2, label: LEG_A, length: 0.22551956570003168, volume: 0.15590263120866749,
  height: 0.25108979947689625}
- {id: 3, label: ARM_B, length: 0.12267745816491701, volume: 0.0881525256789081, height: 0.6409168081494057}
- {id: 4, label: ARM_A, length: 0.045152584797544026, volume: 0.06205149852258336,
  height: 0.7857142857142857}
- {id: 5, label: HEAD_UPARM, length: 0.11396095675800211, volume: 0.17236527367384266,
  height: 0.9166666666666667}
- {id: 6, label: ARM_A, length: 0.19401346573455175, volume: 0.1031377515125932, height: 0.6618279569892473}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
