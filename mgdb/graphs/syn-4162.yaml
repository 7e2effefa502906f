id: syn-4162
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 690
nodes:
- {id: 0, label: ARM_A, length: 0.1779167608001025, volume: 0.0962106615285806, height: 0.9360795454545454}
- {id: 1, label: HEAD, length: 0.05673959798794679, volume: 0.10969813744380219, height: 0.9511784511784511}
- {id: 2, label: BODY, length: 0.024028013528497563, volume: 0.03416827231856134,
  height: 0.8636363636363635}
- {id: 3, label: ARM_B, length: 0.1696719484762084, volume: 0.09813744380218369, height: 0.7434343434343432}
- {id: 4, label: LOWBODY, length: 0.0885886155702747, volume: 0.21335902376364807,
  height: 0.7272727272727272}
- {id: 5, label: LEG_A, length: 0.24646593658576313, volume: 0.2300578034682081, height: 0.4231337767923133}
- {id: 6, label: LEG_B, length: 0.23658912705120683, volume: 0.21836865767501606,
  height: 0.31060606060606055}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
