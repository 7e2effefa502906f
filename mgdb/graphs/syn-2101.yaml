id: syn-2101
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.1864009174707184, volume: 0.14331495006707407, height: 0.9048714998082086}
- {id: 1, label: LEG_B, length: 0.23827333857083344, volume: 0.24169026680578326,
  height: 0.2616033755274262}
- {id: 2, label: BODY, length: 0.06572370457138588, volume: 0.16537486957817857, height: 0.6464135021097045}
- {id: 3, label: HEAD, length: 0.0849277833455105, volume: 0.08227753763601132, height: 0.8600148920327624}
- {id: 4, label: LEG_A, length: 0.23827333857083344, volume: 0.23058578029512594,
  height: 0.2616033755274262}
- {id: 5, label: ARM_A, length: 0.18640091747071838, volume: 0.1367565956178268, height: 0.9056386651323362}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
