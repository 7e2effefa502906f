id: syn-1738
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.21876598457977803, volume: 0.23185056807240517,
  height: 0.374231032125769}
- {id: 1, label: LOWBODY, length: 0.07519955070584215, volume: 0.18390140573849412,
  height: 0.6369408369408368}
- {id: 2, label: LEG_A, length: 0.2231719986455433, volume: 0.24841132293471982, height: 0.2786304604486423}
- {id: 3, label: ARM_B, length: 0.20430458917331165, volume: 0.10677835547852879,
  height: 0.8980405559352926}
- {id: 4, label: BODY, length: 0.01594493963333895, volume: 0.013672251107259776,
  height: 0.7518037518037517}
- {id: 5, label: HEAD, length: 0.08156266918773508, volume: 0.11756210283073369, height: 0.8636363636363635}
- {id: 6, label: ARM_A, length: 0.18105026807445082, volume: 0.09782399383785867,
  height: 0.6141001855287568}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
