# The ClusterFuzzLite build image (docs/fuzzing.md); the build context is the repository.
FROM gcr.io/oss-fuzz-base/base-builder:ubuntu-24-04
# The packages raycert builds with: scripts/setup.sh's list, installed by the script
# itself (as root here, so without sudo), before the sources so this layer stays cached;
# zip packs the seed corpora.
COPY scripts/setup.sh $SRC/raycert-setup.sh
RUN bash $SRC/raycert-setup.sh && apt-get install -y -q --no-install-recommends zip && rm -rf /var/lib/apt/lists/*
COPY . $SRC/raycert
WORKDIR $SRC/raycert
COPY .clusterfuzzlite/build.sh $SRC/
