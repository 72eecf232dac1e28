# micro-benchmarks are added with the collision checker
