id: syn-4098
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 480
nodes:
- {id: 0, label: LOWARM_A, length: 0.09481214506145795, volume: 0.019263308603410127,
  height: 0.6128775834658189}
- {id: 1, label: ARM_B, length: 0.07261134291268018, volume: 0.08251984901731095,
  height: 0.7768537768537769}
- {id: 2, label: LOWBODY, length: 0.053668272542045134, volume: 0.04555512169725368,
  height: 0.6751126126126126}
- {id: 3, label: LOWBODY, length: 0.06589248590928422, volume: 0.13510347520499805,
  height: 0.7094594594594595}
- {id: 4, label: LOWBODY, length: 0.04405236311173955, volume: 0.11492906416764286,
  height: 0.5754504504504504}
- {id: 5, label: LEG_B, length: 0.19845350979837234, volume: 0.2010933229207341, height: 0.2702702702702703}
- {id: 6, label: BODY, length: 0.019695982284869698, volume: 0.021866458414681766,
  height: 0.8085585585585586}
- {id: 7, label: HEAD, length: 0.07297795005179143, volume: 0.10959260705453601, height: 0.9121621621621621}
- {id: 8, label: LEG_A, length: 0.23145044818208396, volume: 0.20148379539242486,
  height: 0.26301911667765326}
- {id: 9, label: ARM_A, length: 0.14638550014567558, volume: 0.06859299752700769,
  height: 0.7243243243243244}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 8]
- [5, 8]
- [6, 7]
- [6, 9]
- [7, 9]
