id: syn-3934
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2790
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2790
nodes:
- {id: 0, label: LEG_A, length: 0.02277258673809984, volume: 0.06128914341415865,
  height: 0.03571428571428572}
- {id: 1, label: LEG_B, length: 0.1201605956141064, volume: 0.06689411478006581, height: 0.2142857142857143}
- {id: 2, label: LEG_A, length: 0.11638400205412106, volume: 0.062142073839405385,
  height: 0.2142857142857143}
- {id: 3, label: BODY_LEGS, length: 0.22985900251098593, volume: 0.48446448154014865,
  height: 0.6512896825396826}
- {id: 4, label: ARM_A, length: 0.19314008059657017, volume: 0.11538930181552334,
  height: 0.7404761904761906}
- {id: 5, label: BODY, length: 0.029183274039894725, volume: 0.03509199463872305,
  height: 0.8821428571428572}
- {id: 6, label: ARM_B, length: 0.16948236265029143, volume: 0.07432679420007311,
  height: 0.7107142857142859}
- {id: 7, label: HEAD, length: 0.086555426170595, volume: 0.09942731814304862, height: 0.9313186813186816}
- {id: 8, label: UNLABELED, length: 0.03246266962533555, volume: 0.0009747776288534179,
  height: 0.4857142857142857}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
