id: syn-4266
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_B, length: 0.13018396080117203, volume: 0.08137877413502656,
  height: 0.7384806973848073}
- {id: 1, label: HEAD_UPARM, length: 0.08475962046904512, volume: 0.1503174808863548,
  height: 0.9038051750380518}
- {id: 2, label: BODY, length: 0.016533973589798336, volume: 0.01606842037061034,
  height: 0.7838660578386606}
- {id: 3, label: LOWBODY, length: 0.08494841469924633, volume: 0.17701179214720747,
  height: 0.6712328767123288}
- {id: 4, label: LEG_B, length: 0.2653242164163454, volume: 0.23506543993779966, height: 0.2833125778331257}
- {id: 5, label: ARM_A, length: 0.16197528042940446, volume: 0.10405598030322663,
  height: 0.7458728486125746}
- {id: 6, label: LEG_A, length: 0.2562745335949885, volume: 0.2361021122197745, height: 0.2814445828144458}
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
