id: syn-4196
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 750
nodes:
- {id: 0, label: ARM_A, length: 0.1619722874220512, volume: 0.08327511527176192, height: 0.8625493096646942}
- {id: 1, label: BODY, length: 0.09360265640630125, volume: 0.22034371943551767, height: 0.6350827991452993}
- {id: 2, label: HEAD, length: 0.089022219263634, volume: 0.1218387592566718, height: 0.8584087481146307}
- {id: 3, label: LEG_A, length: 0.21395265128496263, volume: 0.23361743747380187,
  height: 0.30603038936372273}
- {id: 4, label: ARM_B, length: 0.19565493307515316, volume: 0.08942294257370408,
  height: 0.7874821937321936}
- {id: 5, label: LEG_B, length: 0.24579525254789772, volume: 0.2515020259885427, height: 0.26903200159014123}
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
