# Golden values for the Taguchi and weighted-mean tests, computed by R from the paper's Table 6:
# response tables of means and of signal-to-noise ratios per factor level, the categorical ANOVA
# (factors and the plan's interactions as R factors, aov's sequential sums of squares, which in an
# orthogonal array equal the column sums), and the weighted-mean fits against Ssk and Sku by a
# grid search written here. Run from this folder:  Rscript make_taguchi_golden.R  (writes
# taguchi.csv).

table6 <- read.csv("../../../../shared/reference/spreading_l27_table6.csv")
table6$absLTD <- abs(table6$LTD)
factors <- c("u_tr", "f_vib", "A_vib", "theta_rel")

out <- data.frame(response = character(), kind = character(), source = character(), level = integer(),
                  value = character(), stringsAsFactors = FALSE)
add <- function(response, kind, source, level, value) {
  out[nrow(out) + 1, ] <<- list(response, kind, source, level, sprintf("%.17g", value))
}

sn <- function(y, goal) {
  if (goal == "smaller") -10 * log10(y^2) else -10 * log10(1 / y^2)
}

anova_rows <- function(response, kind, y) {
  d <- table6
  for (f in factors) d[[f]] <- factor(d[[f]])
  d$y <- y
  fit <- aov(y ~ u_tr + f_vib + A_vib + theta_rel + u_tr:f_vib + u_tr:A_vib + u_tr:theta_rel, data = d)
  s <- summary(fit)[[1]]
  names <- trimws(rownames(s))
  names <- gsub(":", "*", names)
  for (k in seq_along(names)) {
    source <- if (names[k] == "Residuals") "Error" else names[k]
    add(response, paste0(kind, "_ss"), source, s[k, "Df"], s[k, "Sum Sq"])
  }
  # Taguchi's 95 % confidence interval of the additive prediction from all four factors (Roy:
  # +- sqrt(F(0.05; 1, error dof) V_e / n_eff), n_eff = N / (1 + the factors' 8 degrees of freedom)).
  error <- which(names == "Residuals")
  n_eff <- nrow(d) / (1 + 8)
  if (kind == "anova_means") {
    add(response, "additive_ci_half", "", s[error, "Df"], sqrt(qf(0.95, 1, s[error, "Df"]) * s[error, "Mean Sq"] / n_eff))
  }
}

for (r in list(c("absLTD", "smaller"), c("SCR", "larger"), c("Sq", "smaller"))) {
  name <- r[1]; goal <- r[2]
  y <- table6[[name]]
  ratio <- sn(y, goal)
  for (f in factors) {
    levels <- sort(unique(table6[[f]]))
    for (k in seq_along(levels)) {
      rows <- table6[[f]] == levels[k]
      add(name, "mean", f, k, mean(y[rows]))
      add(name, "sn", f, k, mean(ratio[rows]))
    }
  }
  anova_rows(name, "anova_means", y)
  anova_rows(name, "anova_sn", ratio)
}

# Weighted means: criteria min-max normalised over the trials, weights multiples of 0.05, each at
# least 0.05, summing to 1; the best R^2 of the line WM = slope * indicator + intercept wins (the
# first in lexicographic order of the weights on a tie).
normalise <- function(v) (v - min(v)) / (max(v) - min(v))
criteria <- cbind(normalise(table6$absLTD), normalise(100 - table6$SCR), normalise(table6$Sq))
for (against in c("Ssk", "Sku")) {
  x <- table6[[against]]
  best <- NULL
  for (a in 1:18) {
    for (b in 1:(19 - a)) {
      c3 <- 20 - a - b
      if (c3 < 1) next
      w <- c(a, b, c3) / 20
      wm <- criteria %*% w
      fit <- lm(wm ~ x)
      r2 <- summary(fit)$r.squared
      if (is.null(best) || r2 > best$r2) best <- list(w = w, r2 = r2, coef = coef(fit))
    }
  }
  add(against, "wm_weight", "absLTD", 1, best$w[1])
  add(against, "wm_weight", "100 - SCR", 2, best$w[2])
  add(against, "wm_weight", "Sq", 3, best$w[3])
  add(against, "wm_slope", "", 0, best$coef[2])
  add(against, "wm_intercept", "", 0, best$coef[1])
  add(against, "wm_r2", "", 0, best$r2)
}

write.csv(out, "taguchi.csv", row.names = FALSE, quote = FALSE)
