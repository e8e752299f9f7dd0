# tailsweep on Debian 12, set up by the same script as a workstation.
FROM debian:12
WORKDIR /src/tailsweep
COPY . .
RUN bash scripts/setup.sh && ln -s /src/tailsweep/build/tools/tailsweep /usr/local/bin/tailsweep
ENTRYPOINT ["tailsweep"]
CMD ["--help"]
