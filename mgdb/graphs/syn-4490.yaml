id: syn-4490
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 915
nodes:
- {id: 0, label: BODY_LEGS, length: 0.3961665447756518, volume: 0.6059365404298873,
  height: 0.45368916797488246}
- {id: 1, label: LOWBODY, length: 0.03282075537105372, volume: 0.017997270556124188,
  height: 0.8717948717948719}
- {id: 2, label: ARM_A, length: 0.22584877580418358, volume: 0.12555441828727396,
  height: 0.7346153846153849}
- {id: 3, label: ARM_B, length: 0.16809714295887293, volume: 0.0836745138178096, height: 0.7283272283272285}
- {id: 4, label: LOWBODY, length: 0.024608113882578983, volume: 0.021664960764244283,
  height: 0.9123931623931627}
- {id: 5, label: BODY, length: 0.06563320162244667, volume: 0.030450358239508694,
  height: 0.855769230769231}
- {id: 6, label: HEAD, length: 0.08682546558521237, volume: 0.11472193790515181, height: 0.9535256410256413}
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
