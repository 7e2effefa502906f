id: syn-2554
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: pose
  name: hands_clasped
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
nodes:
- {id: 0, label: UNLABELED, length: 0.017612886956566664, volume: 0.0009205277692543724,
  height: 0.6910714285714284}
- {id: 1, label: ARM_C, length: 0.30183901320589407, volume: 0.20057277283420272,
  height: 0.7959482038429407}
- {id: 2, label: LEG_B, length: 0.2345446065195994, volume: 0.249053902014933, height: 0.27050264550264547}
- {id: 3, label: UNLABELED, length: 0.01726915610021363, volume: 0.0016364938120077732,
  height: 0.705952380952381}
- {id: 4, label: LOWBODY, length: 0.03084974675601086, volume: 0.03416180832566226,
  height: 0.6891156462585034}
- {id: 5, label: LOWBODY, length: 0.04249978961058092, volume: 0.09747366267771299,
  height: 0.6428571428571428}
- {id: 6, label: HEAD, length: 0.06985380502476578, volume: 0.126112304387849, height: 0.90406162464986}
- {id: 7, label: BODY, length: 0.033373502350202644, volume: 0.050731308172240974,
  height: 0.7455357142857143}
- {id: 8, label: LEG_A, length: 0.23454460651959932, volume: 0.23862125396338343,
  height: 0.27050264550264547}
- {id: 9, label: UNLABELED, length: 0.017612886956566664, volume: 0.0007159660427534007,
  height: 0.6910714285714284}
edges:
- [0, 3]
- [0, 4]
- [0, 9]
- [1, 6]
- [1, 7]
- [2, 5]
- [2, 8]
- [3, 4]
- [3, 9]
- [4, 5]
- [4, 7]
- [4, 9]
- [5, 7]
- [5, 8]
- [6, 7]
