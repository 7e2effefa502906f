id: syn-3306
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: UNLABELED, length: 0.01854200388927732, volume: 0.001214624073849144,
  height: 0.888}
- {id: 1, label: UNLABELED, length: 0.017463447915821367, volume: 0.0009109680553868578,
  height: 0.9039999999999999}
- {id: 2, label: ARM_B, length: 0.1542198616652298, volume: 0.0929187416494595, height: 0.8547338935574231}
- {id: 3, label: LEG_B, length: 0.21027332735040785, volume: 0.24881574152799713,
  height: 0.2565925925925926}
- {id: 4, label: BODY, length: 0.060093222926393026, volume: 0.03388801166039111,
  height: 0.739642857142857}
- {id: 5, label: LOWBODY, length: 0.06835054014166954, volume: 0.1592979472853152,
  height: 0.6213095238095238}
- {id: 6, label: HEAD, length: 0.08263868659457395, volume: 0.12401311793999759, height: 0.8789974937343357}
- {id: 7, label: LEG_A, length: 0.20175630950384765, volume: 0.24122434106643995,
  height: 0.2763888888888889}
- {id: 8, label: ARM_A, length: 0.15512912641140922, volume: 0.09625895785254464,
  height: 0.8562176870748299}
- {id: 9, label: UNLABELED, length: 0.011585868201455372, volume: 0.0005465808332321148,
  height: 0.9066666666666666}
- {id: 10, label: UNLABELED, length: 0.019947605399914633, volume: 0.0009109680553868578,
  height: 0.8879999999999999}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
