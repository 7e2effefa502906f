id: syn-3935
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2940
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2940
nodes:
- {id: 0, label: LEG_B, length: 0.24317611889635343, volume: 0.2397646175034431, height: 0.35229276895943556}
- {id: 1, label: LEG_A, length: 0.2612164808787175, volume: 0.23826217603605862, height: 0.33662551440329214}
- {id: 2, label: LOWBODY, length: 0.07756288917084114, volume: 0.1896832352572931,
  height: 0.799145299145299}
- {id: 3, label: BODY, length: 0.017586216300141923, volume: 0.017904094152998623,
  height: 0.868312757201646}
- {id: 4, label: ARM_A, length: 0.15240090424834907, volume: 0.09302616752222362,
  height: 0.7451851851851851}
- {id: 5, label: ARM_B, length: 0.16236662482053965, volume: 0.09515462626768499,
  height: 0.7241215574548907}
- {id: 6, label: HEAD, length: 0.08569076568505729, volume: 0.126205083260298, height: 0.9502057613168725}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
