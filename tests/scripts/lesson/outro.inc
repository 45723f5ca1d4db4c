echo outro
