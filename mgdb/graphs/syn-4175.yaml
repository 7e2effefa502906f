id: syn-4175
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1080
nodes:
- {id: 0, label: LEG_A, length: 0.20905830754403615, volume: 0.16507090049690945,
  height: 0.31522594866950093}
- {id: 1, label: LEG_B, length: 0.040264172806765315, volume: 0.021815537510604777,
  height: 0.11643835616438354}
- {id: 2, label: UNLABELED, length: 0.01905339614329804, volume: 0.00630226639195249,
  height: 0.1659056316590563}
- {id: 3, label: LEG_A, length: 0.1327737318320024, volume: 0.13089322506362866, height: 0.3283322461404653}
- {id: 4, label: ARM_A, length: 0.12294267029995339, volume: 0.09004969094655194,
  height: 0.6427612140746709}
- {id: 5, label: LEG_B, length: 0.06396214910325235, volume: 0.042782693006908255,
  height: 0.0753424657534247}
- {id: 6, label: LOWBODY, length: 0.13231874670962995, volume: 0.26299842443340204,
  height: 0.5963470319634703}
- {id: 7, label: BODY, length: 0.02924945597127492, volume: 0.027390619318870442,
  height: 0.7591324200913241}
- {id: 8, label: HEAD_UPARM, length: 0.10040169419271969, volume: 0.1577990546600412,
  height: 0.8904109589041095}
- {id: 9, label: ARM_B, length: 0.14997567539706783, volume: 0.09489758817113078,
  height: 0.6500622665006227}
edges:
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
