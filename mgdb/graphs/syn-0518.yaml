id: syn-0518
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16664182604803843, volume: 0.10489745601255185,
  height: 0.7293749999999998}
- {id: 1, label: BODY, length: 0.08555020200456136, volume: 0.19197579289476635, height: 0.6260416666666666}
- {id: 2, label: HEAD, length: 0.09552336310475974, volume: 0.12238036534797714, height: 0.8818359374999999}
- {id: 3, label: LEG_B, length: 0.24298990968465406, volume: 0.24677798946542645,
  height: 0.2574013157894736}
- {id: 4, label: ARM_A, length: 0.16432081592695819, volume: 0.10198363778998096,
  height: 0.7285156249999999}
- {id: 5, label: LEG_A, length: 0.24497388323102826, volume: 0.23198475848929734,
  height: 0.2572408536585365}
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
