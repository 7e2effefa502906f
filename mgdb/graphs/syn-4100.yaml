id: syn-4100
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 540
nodes:
- {id: 0, label: ARM_B, length: 0.17300903475789572, volume: 0.09493075164716956,
  height: 0.7323671497584541}
- {id: 1, label: HEAD, length: 0.0853966496483989, volume: 0.11577248890681727, height: 0.9057971014492754}
- {id: 2, label: BODY, length: 0.014343912205284973, volume: 0.01062256286136883,
  height: 0.7971014492753623}
- {id: 3, label: LOWBODY, length: 0.09148911836714121, volume: 0.24579803684281296,
  height: 0.6805152979066024}
- {id: 4, label: LEG_B, length: 0.23666586095611972, volume: 0.23221729191878446,
  height: 0.2703013572578789}
- {id: 5, label: ARM_A, length: 0.15876168170001534, volume: 0.07798843619739143,
  height: 0.8765432098765432}
- {id: 6, label: LEG_A, length: 0.2403337423651441, volume: 0.22267043162565553, height: 0.28272946859903386}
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
